// SweepSummary: what a sweep reports, per world x mode and over all worlds,
// and its files: DIR/summary.json (schema in docs/experiments.md), summary.csv
// (one row a world x mode x run) and summary.html (sweep_report.h). Built
// only from simulation results and seeded bootstraps -- no wall-clock figure,
// no date -- so the same cell results give the same bytes.
#pragma once

#include "tools/common/exit_status.h"

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tools/sweep/expectations.h"
#include "tools/sweep/sweep_statistics.h"

namespace lagr::tools {

struct RunSummary {
  int run = 1;
  Rate reached_goal_rate;
  Estimate time_s;
  Estimate ratio_to_run1;  // n = 0 for run 1
};

struct GroupSummary {  // one world x mode
  std::string world;
  std::string mode;
  int cells = 0;
  int complete = 0;
  int failed = 0;
  Rate reached_goal_rate;  // every run of every seed
  std::vector<RunSummary> runs;
  Estimate last_over_first;  // the last run's ratio to run 1
};

struct AllWorldsSummary {  // one mode, every world pooled (strata = worlds)
  std::string mode;
  Rate reached_goal_rate;
  std::vector<Estimate> ratio_to_run1;  // index k - 1; n = 0 for run 1
};

struct Attribution {  // a learn-no-<component> mode against learn, at one run index
  std::string component;
  ModeComparison comparison;  // time ratio learn-no-X / learn: above 1 means the component helps
};

// Task eval: one world group (a world file, a family's generated worlds
// FAMILY-*, or all), over its cells' eval.json.
struct EvalGroupSummary {
  std::string group;
  std::vector<std::string> worlds;
  int cells = 0;
  int complete = 0;
  int failed = 0;
  int64_t points = 0;  // pooled over the complete cells: every point, the truly OBSTACLE ones, the truly GROUND ones
  int64_t obstacle_points = 0;
  int64_t ground_points = 0;
  std::vector<Estimate> metrics;  // one a metric of EvalMetrics(), in its order; n = the cells where it is defined
};

struct SweepSummary {
  std::string experiment;
  std::string file;
  ExperimentTask task = ExperimentTask::kCourse;
  int runs = 0;
  int cells = 0;
  int complete = 0;
  int failed = 0;
  int missing = 0;
  stats::BootstrapOptions bootstrap;
  std::vector<GroupSummary> groups;
  std::vector<AllWorldsSummary> all_worlds;  // only with more than one world
  std::vector<ModeComparison> comparisons;   // learn vs geometry, learn vs memory, per run, per world and all
  std::vector<Attribution> attribution;      // per component, run and world (and all)
  std::vector<ExpectationResult> expectations;
  std::vector<CellResult> cells_results;
  std::vector<EvalGroupSummary> eval_groups;  // task eval (then groups, all_worlds, ... are empty)
};

SweepSummary Summarize(const SweepStatistics& statistics);

// Pieces of summary.json and summary.csv that both tasks' summaries hold.
nlohmann::json OptionalNumber(const std::optional<double>& v);  // null when absent
std::string CsvNumber(double v);                                 // "" when not finite
nlohmann::json EstimateJson(const Estimate& e);  // null when n = 0
nlohmann::json CellCountsJson(const SweepSummary& summary);
nlohmann::json BootstrapJson(const SweepSummary& summary);
nlohmann::json ExpectationsJson(const SweepSummary& summary);

nlohmann::json ToJson(const SweepSummary& summary);
std::string ToCsv(const SweepSummary& summary);

// `lagr sweep`'s exit status once the summary is written: kExitOk when every
// cell is complete and every expectation passed; kExitCellsIncomplete when a
// cell failed or is missing (expectations then cannot be trusted); else
// kExitCheckFailed when an expectation failed (tools/common/exit_status.h).
int SweepExitStatus(const SweepSummary& summary);

// Writes DIR/summary.json, summary.csv, summary.html and junit.xml (when the
// experiment has expectations), each whole.
void WriteSweepSummary(const SweepSummary& summary, const std::string& sweep_dir);

}  // namespace lagr::tools
