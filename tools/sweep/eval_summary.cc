#include "tools/sweep/eval_summary.h"

#include <algorithm>

#include <fmt/format.h>

#include "tools/sweep/eval_metrics.h"

namespace lagr::tools {
std::vector<EvalGroupSummary> SummarizeEvalGroups(const SweepStatistics& statistics) {
  std::vector<EvalGroupSummary> groups;
  for (const std::string& name : statistics.experiment().EvalGroups()) {
    EvalGroupSummary g;
    g.group = name;
    g.worlds = statistics.WorldsOf(name);
    for (const CellResult& r : statistics.results()) {
      if (std::find(g.worlds.begin(), g.worlds.end(), r.cell.world) == g.worlds.end()) continue;
      ++g.cells;
      g.failed += r.state == CellState::kFailed ? 1 : 0;
      if (r.state != CellState::kComplete) continue;
      ++g.complete;
      g.points += r.eval.points;
      g.obstacle_points += r.eval.obstacle_points;
      g.ground_points += r.eval.ground_points;
    }
    for (const EvalMetric& m : EvalMetrics()) g.metrics.push_back(statistics.EvalMetricOf(name, m.name));
    groups.push_back(std::move(g));
  }
  return groups;
}

nlohmann::json EvalSummaryJson(const SweepSummary& s) {
  const std::vector<EvalMetric>& metrics = EvalMetrics();
  nlohmann::json groups = nlohmann::json::array();
  for (const EvalGroupSummary& g : s.eval_groups) {
    nlohmann::json values = nlohmann::json::object();
    for (std::size_t k = 0; k < metrics.size(); ++k) values[metrics[k].name] = EstimateJson(g.metrics[k]);
    groups.push_back({{"group", g.group},
                      {"worlds", g.worlds},
                      {"cells", g.cells},
                      {"complete", g.complete},
                      {"failed", g.failed},
                      {"points", g.points},
                      {"obstacle_points", g.obstacle_points},
                      {"ground_points", g.ground_points},
                      {"metrics", values}});
  }
  nlohmann::json cells = nlohmann::json::array();
  for (const CellResult& r : s.cells_results) {
    nlohmann::json c = {{"world", r.cell.world}, {"mode", r.cell.mode}, {"seed", r.cell.seed},
                        {"dir", r.cell.dir},     {"state", ToString(r.state)}};
    if (r.state == CellState::kComplete) {
      nlohmann::json values = nlohmann::json::object();
      for (std::size_t k = 0; k < metrics.size(); ++k) values[metrics[k].name] = OptionalNumber(r.eval.metrics.at(k));
      c["metrics"] = values;
      c["points"] = r.eval.points;
      c["obstacle_points"] = r.eval.obstacle_points;
      c["ground_points"] = r.eval.ground_points;
      c["reached_goal"] = r.eval.reached_goal;
      c["time_s"] = r.eval.time_s;
      c["report"] = r.has_report ? nlohmann::json(r.cell.dir + "/eval.md") : nlohmann::json(nullptr);
    }
    if (r.state == CellState::kFailed) c["failure"] = r.failure;
    cells.push_back(c);
  }
  return {{"experiment", s.experiment},
          {"file", s.file},
          {"task", ToString(s.task)},
          {"cells", CellCountsJson(s)},
          {"bootstrap", BootstrapJson(s)},
          {"groups", groups},
          {"expectations", ExpectationsJson(s)},
          {"cell_results", cells}};
}

std::string EvalSummaryCsv(const SweepSummary& s) {
  const std::vector<EvalMetric>& metrics = EvalMetrics();
  std::string out = "group,cells,complete,points,obstacle_points,ground_points,metric,n,median,iqm,ci_lower,ci_upper\n";
  for (const EvalGroupSummary& g : s.eval_groups) {
    for (std::size_t k = 0; k < metrics.size(); ++k) {
      const Estimate& e = g.metrics[k];
      out += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{}\n", g.group, g.cells, g.complete, g.points,
                         g.obstacle_points, g.ground_points, metrics[k].name, e.n, CsvNumber(e.median),
                         CsvNumber(e.iqm), CsvNumber(e.ci_lower), CsvNumber(e.ci_upper));
    }
  }
  return out;
}

}  // namespace lagr::tools
