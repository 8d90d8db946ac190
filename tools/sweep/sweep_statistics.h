// SweepStatistics: the statistics of a sweep's cells, by the recommendations
// of Agarwal et al. (2021, "Deep reinforcement learning at the edge of the
// statistical precipice") for few runs: interquartile means and medians with
// stratified bootstrap 95 % intervals (tools/stats/), over the seeds of each
// world x mode.
//
// Every quantity is a list of per-seed values, so that anything compared is
// paired by seed: a run-k-over-run-1 ratio is t_k / t_1 of each seed; a time
// ratio of mode A to B at run k is t_A / t_B of each seed that both ran. Over
// all worlds ("all") the per-seed values of every world are pooled with each
// world file a stratum of the bootstrap, and the generated worlds of a family
// one stratum together (StrataOf); times are never pooled across worlds
// (their scales differ), ratios and rates are. A run that did not reach the
// goal counts with the time it was stopped at (the world's time limit): the
// worst it can be, so a failure never makes a mode look faster.
//
// Each statistic's bootstrap draws from its own stream, seeded by a hash of
// its name (seed_stream.h), so the same results give the same numbers, and
// adding a statistic never shifts another.
#pragma once

#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "tools/stats/stratified_bootstrap.h"
#include "tools/sweep/cell_folder.h"
#include "tools/sweep/experiment.h"
#include "tools/sweep/sweep_cell.h"

namespace lagr::tools {

// A complete cell of task eval, from its eval.json.
struct EvalCellScores {
  std::vector<std::optional<double>> metrics;  // one a metric of EvalMetrics(), in its order; nullopt: undefined
  int64_t points = 0;                          // the `all` tally's points, and of each true class
  int64_t obstacle_points = 0;
  int64_t ground_points = 0;
  bool reached_goal = false;                   // the drive's
  double time_s = 0.0;
};

// A cell as read back from its folder.
struct CellResult {
  SweepCell cell;
  CellState state = CellState::kMissing;
  std::string output_digest;    // complete cells
  std::vector<double> times_s;  // per run; the course's time limit for a run that did not reach the goal
  std::vector<bool> reached;    // per run
  bool has_report = false;      // report.html is there (eval.md, for a cell of task eval)
  std::string failure;          // failed cells: reason and the last line of stderr
  EvalCellScores eval;          // complete cells of task eval
};

// Reads every cell's results.json (eval.json for a cell of task eval) or
// failed.json; throws std::runtime_error naming a results.json that is not
// what `lagr course` writes (an eval.json not what `lagr eval` writes).
std::vector<CellResult> ReadCellResults(const std::string& sweep_dir, const std::vector<SweepCell>& cells);

constexpr double kNotANumber = std::numeric_limits<double>::quiet_NaN();

// An aggregate of per-seed values: IQM and median, and the bootstrap interval of the IQM.
struct Estimate {
  int n = 0;  // values (seeds, pooled over worlds for "all")
  double iqm = kNotANumber;
  double median = kNotANumber;
  double ci_lower = kNotANumber;
  double ci_upper = kNotANumber;
};

// A proportion with its bootstrap interval.
struct Rate {
  int n = 0;
  double value = kNotANumber;
  double ci_lower = kNotANumber;
  double ci_upper = kNotANumber;
};

struct ModeComparison {
  std::string world;  // or "all"
  std::string mode;
  std::string baseline;
  int run = 0;
  int paired_seeds = 0;
  Estimate time_ratio;                 // per seed t_mode / t_baseline
  Rate probability_of_improvement;     // P(a mode run is faster than a baseline run), rliable's
};

class SweepStatistics {
 public:
  SweepStatistics(const Experiment& experiment, std::vector<CellResult> results,
                  stats::BootstrapOptions bootstrap = {});

  // `world` may be "all" except for TimeAt; run is 1-based.
  Estimate TimeAt(const std::string& world, const std::string& mode, int run) const;
  Estimate RatioToRun1(const std::string& world, const std::string& mode, int run) const;
  // run 0: every run of every seed.
  Rate ReachedGoalRate(const std::string& world, const std::string& mode, int run) const;
  ModeComparison Compare(const std::string& world, const std::string& mode, const std::string& baseline,
                         int run) const;
  // Task eval: a metric of EvalMetrics() over the complete cells of `scope`
  // (a world, FAMILY-* or "all": StrataOf), the cells where it is undefined
  // left out (n counts the cells used).
  Estimate EvalMetricOf(const std::string& scope, const std::string& metric) const;
  // Cells of the world (or all worlds) and mode that are not complete.
  int IncompleteCells(const std::string& world, const std::string& mode) const;

  const std::vector<CellResult>& results() const { return results_; }
  const Experiment& experiment() const { return experiment_; }
  const stats::BootstrapOptions& bootstrap() const { return bootstrap_; }
  // The worlds a "world" argument stands for (FAMILY-*: the generated worlds of the family).
  std::vector<std::string> WorldsOf(const std::string& world) const;
  // The bootstrap's strata for a scope, as groups of worlds: a world alone; for
  // "all", each world file alone and the generated worlds of one family
  // together (courses drawn from one generator are samples of one population,
  // and with one seed a course a stratum of its own would have no spread);
  // for FAMILY-*, that family's one stratum.
  std::vector<std::vector<std::string>> StrataOf(const std::string& world) const;

 private:
  std::vector<const CellResult*> Complete(const std::string& world, const std::string& mode) const;
  // One stratum a world of `world` (empty ones dropped), one sample a complete
  // cell of `mode` for which `sample` gives one (a non-empty Sample).
  std::vector<stats::Stratum> PerSeed(const std::string& world, const std::string& mode,
                                      const std::function<stats::Sample(const CellResult&)>& sample) const;
  stats::BootstrapOptions OptionsFor(const std::string& label) const;
  Estimate EstimateOf(const std::vector<stats::Stratum>& strata, const std::string& label) const;

  Experiment experiment_;
  std::vector<CellResult> results_;
  stats::BootstrapOptions bootstrap_;
};

}  // namespace lagr::tools
