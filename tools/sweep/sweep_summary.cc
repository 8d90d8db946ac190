#include "tools/sweep/sweep_summary.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "tools/common/atomic_file.h"
#include "tools/sweep/eval_summary.h"
#include "tools/sweep/sweep_report.h"

namespace lagr::tools {
namespace {

nlohmann::json Json(const Estimate& e) { return EstimateJson(e); }

nlohmann::json Json(const Rate& r) {
  if (r.n == 0) return nullptr;
  return {{"value", r.value}, {"ci_lower", r.ci_lower}, {"ci_upper", r.ci_upper}};
}

nlohmann::json Json(const ModeComparison& c) {
  return {{"world", c.world},
          {"mode", c.mode},
          {"baseline", c.baseline},
          {"run", c.run},
          {"paired_seeds", c.paired_seeds},
          {"time_ratio", Json(c.time_ratio)},
          {"probability_of_improvement", Json(c.probability_of_improvement)}};
}

// The worlds a comparison is reported for: each, and all of them together when there are several.
std::vector<std::string> Scopes(const Experiment& x) {
  std::vector<std::string> scopes;
  for (const ExperimentWorld& w : x.worlds) scopes.push_back(w.name);
  if (x.worlds.size() > 1) scopes.push_back("all");
  return scopes;
}

}  // namespace

nlohmann::json OptionalNumber(const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); }

std::string CsvNumber(double v) { return std::isfinite(v) ? fmt::format("{:.6g}", v) : ""; }

nlohmann::json EstimateJson(const Estimate& e) {
  if (e.n == 0) return nullptr;
  return {{"n", e.n}, {"iqm", e.iqm}, {"median", e.median}, {"ci_lower", e.ci_lower}, {"ci_upper", e.ci_upper}};
}

nlohmann::json CellCountsJson(const SweepSummary& s) {
  return {{"total", s.cells}, {"complete", s.complete}, {"failed", s.failed}, {"missing", s.missing}};
}

nlohmann::json BootstrapJson(const SweepSummary& s) {
  return {{"method", "stratified percentile bootstrap (Agarwal et al. 2021)"},
          {"resamples", s.bootstrap.resamples},
          {"confidence", s.bootstrap.confidence},
          {"seed", s.bootstrap.seed}};
}

nlohmann::json ExpectationsJson(const SweepSummary& s) {
  nlohmann::json expectations = nlohmann::json::array();
  for (const ExpectationResult& r : s.expectations) {
    const Expectation& x = r.expectation;
    expectations.push_back({{"description", x.Describe()},
                            {"location", x.location},
                            {"world", x.world},
                            {"mode", x.mode},
                            {"metric", x.metric},
                            {"run", x.run},
                            {"baseline", x.baseline},
                            {"on", x.on},
                            {"at_most", OptionalNumber(x.at_most)},
                            {"at_least", OptionalNumber(x.at_least)},
                            {"measured", r.measured},
                            {"point", r.point},
                            {"ci_lower", r.ci_lower},
                            {"ci_upper", r.ci_upper},
                            {"n", r.n},
                            {"incomplete_cells", r.incomplete_cells},
                            {"passed", r.passed},
                            {"message", r.message}});
  }
  return expectations;
}

SweepSummary Summarize(const SweepStatistics& statistics) {
  const Experiment& x = statistics.experiment();
  SweepSummary s;
  s.experiment = x.name;
  s.file = x.file;
  s.task = x.task;
  s.runs = x.runs;
  s.bootstrap = statistics.bootstrap();
  s.cells_results = statistics.results();
  for (const CellResult& r : s.cells_results) {
    ++s.cells;
    s.complete += r.state == CellState::kComplete ? 1 : 0;
    s.failed += r.state == CellState::kFailed ? 1 : 0;
  }
  s.missing = s.cells - s.complete - s.failed;
  if (x.task == ExperimentTask::kEval) {
    s.eval_groups = SummarizeEvalGroups(statistics);
    s.expectations = CheckExpectations(statistics);
    return s;
  }
  for (const ExperimentWorld& world : x.worlds) {
    for (const ExperimentMode& mode : x.modes) {
      GroupSummary g;
      g.world = world.name;
      g.mode = mode.name;
      for (const CellResult& r : s.cells_results) {
        if (r.cell.world != g.world || r.cell.mode != g.mode) continue;
        ++g.cells;
        g.complete += r.state == CellState::kComplete ? 1 : 0;
        g.failed += r.state == CellState::kFailed ? 1 : 0;
      }
      g.reached_goal_rate = statistics.ReachedGoalRate(g.world, g.mode, 0);
      for (int k = 1; k <= x.runs; ++k) {
        RunSummary run;
        run.run = k;
        run.reached_goal_rate = statistics.ReachedGoalRate(g.world, g.mode, k);
        run.time_s = statistics.TimeAt(g.world, g.mode, k);
        if (k > 1) run.ratio_to_run1 = statistics.RatioToRun1(g.world, g.mode, k);
        g.runs.push_back(run);
      }
      if (x.runs > 1) g.last_over_first = g.runs.back().ratio_to_run1;
      s.groups.push_back(std::move(g));
    }
  }
  if (x.worlds.size() > 1) {
    for (const ExperimentMode& mode : x.modes) {
      AllWorldsSummary a;
      a.mode = mode.name;
      a.reached_goal_rate = statistics.ReachedGoalRate("all", mode.name, 0);
      a.ratio_to_run1.resize(x.runs);
      for (int k = 2; k <= x.runs; ++k) a.ratio_to_run1[k - 1] = statistics.RatioToRun1("all", mode.name, k);
      s.all_worlds.push_back(std::move(a));
    }
  }
  // `mode` against `baseline` at every run index, each run for every scope.
  const auto at_every_run = [&](const std::string& mode, const std::string& baseline) {
    std::vector<ModeComparison> out;
    for (int k = 1; k <= x.runs; ++k) {
      for (const std::string& scope : Scopes(x)) out.push_back(statistics.Compare(scope, mode, baseline, k));
    }
    return out;
  };
  for (const char* baseline : {"geometry", "memory"}) {
    if (!x.FindMode("learn") || !x.FindMode(baseline)) continue;
    for (ModeComparison& c : at_every_run("learn", baseline)) s.comparisons.push_back(std::move(c));
  }
  // A mode that changes its preset (starts from other cells' models, or runs
  // its own planner or vehicle file) against the same preset as shipped (the
  // first mode of that preset that changes nothing), at every run.
  for (const ExperimentMode& mode : x.modes) {
    if (!mode.varies_preset()) continue;
    const auto cold = std::find_if(x.modes.begin(), x.modes.end(), [&](const ExperimentMode& m) {
      return !m.varies_preset() && m.course_mode() == mode.course_mode();
    });
    if (cold == x.modes.end()) continue;
    for (ModeComparison& c : at_every_run(mode.name, cold->name)) s.comparisons.push_back(std::move(c));
  }
  if (x.FindMode("learn")) {
    const std::string prefix = "learn-no-";
    for (const ExperimentMode& mode : x.modes) {
      if (mode.name.rfind(prefix, 0) != 0 || mode.name.size() == prefix.size()) continue;
      for (ModeComparison& c : at_every_run(mode.name, "learn")) {
        s.attribution.push_back({mode.name.substr(prefix.size()), std::move(c)});
      }
    }
  }
  s.expectations = CheckExpectations(statistics);
  return s;
}

nlohmann::json ToJson(const SweepSummary& s) {
  if (s.task == ExperimentTask::kEval) return EvalSummaryJson(s);
  nlohmann::json groups = nlohmann::json::array();
  for (const GroupSummary& g : s.groups) {
    nlohmann::json runs = nlohmann::json::array();
    for (const RunSummary& r : g.runs) {
      runs.push_back({{"run", r.run},
                      {"reached_goal_rate", Json(r.reached_goal_rate)},
                      {"time_s", Json(r.time_s)},
                      {"ratio_to_run1", Json(r.ratio_to_run1)}});
    }
    groups.push_back({{"world", g.world},
                      {"mode", g.mode},
                      {"cells", g.cells},
                      {"complete", g.complete},
                      {"failed", g.failed},
                      {"reached_goal_rate", Json(g.reached_goal_rate)},
                      {"runs", runs},
                      {"last_over_first", Json(g.last_over_first)}});
  }
  nlohmann::json all_worlds = nlohmann::json::array();
  for (const AllWorldsSummary& a : s.all_worlds) {
    nlohmann::json ratios = nlohmann::json::array();
    for (std::size_t k = 0; k < a.ratio_to_run1.size(); ++k) {
      ratios.push_back({{"run", k + 1}, {"ratio_to_run1", Json(a.ratio_to_run1[k])}});
    }
    all_worlds.push_back({{"mode", a.mode}, {"reached_goal_rate", Json(a.reached_goal_rate)}, {"runs", ratios}});
  }
  nlohmann::json comparisons = nlohmann::json::array();
  for (const ModeComparison& c : s.comparisons) comparisons.push_back(Json(c));
  nlohmann::json attribution = nlohmann::json::array();
  for (const Attribution& a : s.attribution) {
    nlohmann::json j = Json(a.comparison);
    j["component"] = a.component;
    const Estimate& e = a.comparison.time_ratio;
    j["rise_percent"] = e.n == 0 ? nlohmann::json(nullptr)
                                 : nlohmann::json({{"iqm", (e.iqm - 1) * 100},
                                                   {"median", (e.median - 1) * 100},
                                                   {"ci_lower", (e.ci_lower - 1) * 100},
                                                   {"ci_upper", (e.ci_upper - 1) * 100}});
    attribution.push_back(j);
  }
  nlohmann::json cells = nlohmann::json::array();
  for (const CellResult& r : s.cells_results) {
    nlohmann::json c = {{"world", r.cell.world}, {"mode", r.cell.mode}, {"seed", r.cell.seed},
                        {"dir", r.cell.dir},     {"state", ToString(r.state)}};
    if (r.state == CellState::kComplete) {
      c["output_digest"] = r.output_digest;
      c["times_s"] = r.times_s;
      c["reached_goal"] = r.reached;
      c["report"] = r.has_report ? nlohmann::json(r.cell.dir + "/report.html") : nlohmann::json(nullptr);
    }
    if (r.state == CellState::kFailed) c["failure"] = r.failure;
    cells.push_back(c);
  }
  return {{"experiment", s.experiment},
          {"file", s.file},
          {"runs", s.runs},
          {"cells", CellCountsJson(s)},
          {"bootstrap", BootstrapJson(s)},
          {"groups", groups},
          {"all_worlds", all_worlds},
          {"comparisons", comparisons},
          {"attribution", attribution},
          {"expectations", ExpectationsJson(s)},
          {"cell_results", cells}};
}

std::string ToCsv(const SweepSummary& s) {
  if (s.task == ExperimentTask::kEval) return EvalSummaryCsv(s);
  std::string out =
      "world,mode,run,cells,complete,reached_goal_rate,time_median_s,time_iqm_s,time_ci_lower_s,time_ci_upper_s,"
      "ratio_to_run1_median,ratio_to_run1_iqm,ratio_to_run1_ci_lower,ratio_to_run1_ci_upper\n";
  for (const GroupSummary& g : s.groups) {
    for (const RunSummary& r : g.runs) {
      out += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", g.world, g.mode, r.run, g.cells, g.complete,
                         CsvNumber(r.reached_goal_rate.value), CsvNumber(r.time_s.median), CsvNumber(r.time_s.iqm),
                         CsvNumber(r.time_s.ci_lower), CsvNumber(r.time_s.ci_upper),
                         CsvNumber(r.ratio_to_run1.median), CsvNumber(r.ratio_to_run1.iqm),
                         CsvNumber(r.ratio_to_run1.ci_lower), CsvNumber(r.ratio_to_run1.ci_upper));
    }
  }
  return out;
}

int SweepExitStatus(const SweepSummary& s) {
  if (s.complete < s.cells) return kExitCellsIncomplete;
  for (const ExpectationResult& r : s.expectations) {
    if (!r.passed) return kExitCheckFailed;
  }
  return kExitOk;
}

void WriteSweepSummary(const SweepSummary& s, const std::string& sweep_dir) {
  WriteFileAtomically(sweep_dir + "/summary.json", std::string_view(ToJson(s).dump(2) + "\n"));
  WriteFileAtomically(sweep_dir + "/summary.csv", std::string_view(ToCsv(s)));
  WriteFileAtomically(sweep_dir + "/summary.html", std::string_view(RenderSweepReportHtml(s)));
  if (!s.expectations.empty()) {
    WriteFileAtomically(sweep_dir + "/junit.xml", std::string_view(JUnitXml(s.experiment, s.expectations)));
  }
}

}  // namespace lagr::tools
