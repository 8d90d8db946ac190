// EvalMetrics: what the summary of an experiment of `task: eval` aggregates
// from each cell's eval.json (`lagr eval`, docs/evaluation.md "Outputs"), one
// value a cell: percent correct overall, within and beyond stereo range, the
// recall of each class, balanced accuracy overall and beyond stereo, and the
// two trivial baselines. A value is undefined in a cell (null in eval.json, or
// a percentage of no points) and then left out of that metric.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace lagr::tools {

struct EvalMetric {
  std::string name;   // summary.json's key and an expectation's `metric`
  std::string tally;  // eval.json's top-level tally: all, within_stereo, beyond_stereo
  std::string path;   // within the tally, dotted: "percent_correct", "obstacle.recall", "baselines.majority"
  std::string doc;    // for the docs and the report's headings
};

// Every metric, in the order the summary lists them.
const std::vector<EvalMetric>& EvalMetrics();
const EvalMetric* FindEvalMetric(const std::string& name);
// The position of metric `name` in EvalMetrics(); throws std::invalid_argument for no such metric.
std::size_t EvalMetricIndex(const std::string& name);
std::vector<std::string> EvalMetricNames();

// The metric's value in a cell's eval.json; nullopt where it is undefined (a
// null, or a tally of no points for a share of its points). Throws
// std::runtime_error when eval.json lacks the tally or the key.
std::optional<double> EvalMetricValue(const nlohmann::json& eval, const EvalMetric& metric);

}  // namespace lagr::tools
