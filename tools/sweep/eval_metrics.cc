#include "tools/sweep/eval_metrics.h"

#include <stdexcept>

#include <fmt/format.h>

namespace lagr::tools {

const std::vector<EvalMetric>& EvalMetrics() {
  static const std::vector<EvalMetric> m = {
      {"percent_correct", "all", "percent_correct", "percent correct, all points"},
      {"within_stereo_percent_correct", "within_stereo", "percent_correct", "percent correct within stereo range"},
      {"beyond_stereo_percent_correct", "beyond_stereo", "percent_correct", "percent correct beyond stereo range"},
      {"obstacle_recall", "all", "obstacle.recall", "obstacle recall (%), all points"},
      {"ground_recall", "all", "ground.recall", "ground recall (%), all points"},
      {"balanced_accuracy", "all", "balanced_accuracy", "balanced accuracy (%), all points"},
      {"beyond_stereo_balanced_accuracy", "beyond_stereo", "balanced_accuracy",
       "balanced accuracy (%) beyond stereo range"},
      {"beyond_stereo_obstacle_recall", "beyond_stereo", "obstacle.recall", "obstacle recall (%) beyond stereo range"},
      {"always_ground_percent_correct", "all", "baselines.always_ground",
       "baseline: percent correct of always GROUND, all points"},
      {"majority_percent_correct", "all", "baselines.majority",
       "baseline: percent correct of always the majority class, all points"},
  };
  return m;
}

const EvalMetric* FindEvalMetric(const std::string& name) {
  for (const EvalMetric& m : EvalMetrics()) {
    if (m.name == name) return &m;
  }
  return nullptr;
}

std::size_t EvalMetricIndex(const std::string& name) {
  const EvalMetric* m = FindEvalMetric(name);
  if (!m) throw std::invalid_argument("no eval metric " + name);
  return static_cast<std::size_t>(m - EvalMetrics().data());
}

std::vector<std::string> EvalMetricNames() {
  std::vector<std::string> names;
  for (const EvalMetric& m : EvalMetrics()) names.push_back(m.name);
  return names;
}

std::optional<double> EvalMetricValue(const nlohmann::json& eval, const EvalMetric& metric) {
  const nlohmann::json& tally = eval.at(metric.tally);
  // A share of no points (eval.json writes 0 for it) is undefined, as a recall of no points is null.
  if (tally.at("points").get<int64_t>() == 0) return std::nullopt;
  const nlohmann::json* v = &tally;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = metric.path.find('.', start);
    v = &v->at(metric.path.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  if (v->is_null()) return std::nullopt;
  if (!v->is_number()) throw std::runtime_error(fmt::format("{}.{} is not a number", metric.tally, metric.path));
  return v->get<double>();
}

}  // namespace lagr::tools
