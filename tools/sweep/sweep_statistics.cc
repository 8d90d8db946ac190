#include "tools/sweep/sweep_statistics.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "tools/common/atomic_file.h"
#include "tools/common/hash.h"
#include "tools/common/seed_stream.h"
#include "tools/stats/probability_of_improvement.h"
#include "tools/stats/robust_statistics.h"
#include "tools/sweep/eval_metrics.h"

namespace lagr::tools {
namespace {

namespace fs = std::filesystem;

std::vector<double> Pooled(const std::vector<stats::Stratum>& strata) {
  std::vector<double> all;
  for (const stats::Stratum& s : strata) {
    for (const stats::Sample& x : s) all.insert(all.end(), x.begin(), x.end());
  }
  return all;
}

double PooledIqm(const std::vector<stats::Stratum>& strata) { return stats::InterquartileMean(Pooled(strata)); }
double PooledMean(const std::vector<stats::Stratum>& strata) { return stats::Mean(Pooled(strata)); }

// strata = {mode world 1, baseline world 1, mode world 2, ...}: the mean over worlds.
double MeanProbabilityOfImprovement(const std::vector<stats::Stratum>& strata) {
  double sum = 0.0;
  for (std::size_t w = 0; w + 1 < strata.size(); w += 2) {
    sum += stats::ProbabilityOfImprovement(Pooled({strata[w]}), Pooled({strata[w + 1]}));
  }
  return sum / static_cast<double>(strata.size() / 2);
}

void RemoveEmpty(std::vector<stats::Stratum>& strata) {
  std::erase_if(strata, [](const stats::Stratum& s) { return s.empty(); });
}

// A complete cell of task eval: its metrics and point counts from eval.json, eval.md beside it.
void ReadEvalCell(const fs::path& dir, CellResult& r) {
  const std::string path = (dir / "eval.json").string();
  try {
    const nlohmann::json j = nlohmann::json::parse(ReadFileToString(path));
    if (j.at("seed").get<int64_t>() != r.cell.seed) throw std::runtime_error("its seed is not the cell's");
    for (const EvalMetric& m : EvalMetrics()) r.eval.metrics.push_back(EvalMetricValue(j, m));
    const nlohmann::json& all = j.at("all");
    r.eval.points = all.at("points").get<int64_t>();
    r.eval.obstacle_points = all.at("obstacle").at("points").get<int64_t>();
    r.eval.ground_points = all.at("ground").at("points").get<int64_t>();
    r.eval.reached_goal = j.at("reached_goal").get<bool>();
    r.eval.time_s = j.at("time_s").get<double>();
  } catch (const std::exception& e) {
    throw std::runtime_error(fmt::format("{}: not a lagr eval results file: {}", path, e.what()));
  }
  r.has_report = fs::is_regular_file(dir / "eval.md");
}

}  // namespace

std::vector<CellResult> ReadCellResults(const std::string& sweep_dir, const std::vector<SweepCell>& cells) {
  std::vector<CellResult> out;
  for (const SweepCell& cell : cells) {
    CellResult r;
    r.cell = cell;
    r.state = ReadCellState(sweep_dir, cell);
    const fs::path dir = fs::path(sweep_dir) / cell.dir;
    if (r.state == CellState::kComplete && IsEvalCell(cell)) {
      ReadEvalCell(dir, r);
    } else if (r.state == CellState::kComplete) {
      const std::string path = (dir / "results.json").string();
      try {
        const nlohmann::json j = nlohmann::json::parse(ReadFileToString(path));
        if (j.at("seed").get<int64_t>() != cell.seed) throw std::runtime_error("its seed is not the cell's");
        r.output_digest = j.at("output_digest").get<std::string>();
        // A run that did not reach the goal counts with the course's time
        // limit, whenever it ended: a tip or a fault ends a run early, and its
        // short time must not make a mode look faster. (Files from before
        // results.json gave the limit count with the time they ended at.)
        const double limit_s = j.value("time_limit_s", 0.0);
        for (const nlohmann::json& run : j.at("runs")) {
          const bool reached = run.at("reached_goal").get<bool>();
          const double time_s = run.at("time_s").get<double>();
          r.times_s.push_back(reached ? time_s : std::max(time_s, limit_s));
          r.reached.push_back(reached);
        }
      } catch (const std::exception& e) {
        throw std::runtime_error(fmt::format("{}: not a lagr course results file: {}", path, e.what()));
      }
      r.has_report = fs::is_regular_file(dir / "report.html");
    } else if (r.state == CellState::kFailed) {
      try {
        const nlohmann::json j = nlohmann::json::parse(ReadFileToString((dir / "failed.json").string()));
        r.failure = j.value("reason", "failed");
        const std::string last = LastLinesOf(j.value("stderr_tail", ""), 2);
        if (!last.empty()) r.failure += ": " + last;
      } catch (const std::exception& e) {
        r.failure = fmt::format("failed (failed.json unreadable: {})", e.what());
      }
    }
    out.push_back(std::move(r));
  }
  return out;
}

SweepStatistics::SweepStatistics(const Experiment& experiment, std::vector<CellResult> results,
                                 stats::BootstrapOptions bootstrap)
    : experiment_(experiment), results_(std::move(results)), bootstrap_(bootstrap) {}

std::vector<std::string> SweepStatistics::WorldsOf(const std::string& world) const {
  if (world != "all" && !experiment_.HasWorld(world)) {  // FAMILY-*: the family's generated worlds
    std::vector<std::string> names;
    for (const ExperimentWorld& w : experiment_.worlds) {
      if (w.generated() && FamilyGroupName(w.family) == world) names.push_back(w.name);
    }
    return names;
  }
  if (world != "all") return {world};
  std::vector<std::string> names;
  for (const ExperimentWorld& w : experiment_.worlds) names.push_back(w.name);
  return names;
}

std::vector<std::vector<std::string>> SweepStatistics::StrataOf(const std::string& world) const {
  if (world != "all" && !experiment_.HasWorld(world)) return {WorldsOf(world)};
  if (world != "all") return {{world}};
  std::vector<std::vector<std::string>> strata;
  std::vector<std::string> families;  // families[i]: the family of strata[i], "" for a world file
  for (const ExperimentWorld& w : experiment_.worlds) {
    const auto it = std::find(families.begin(), families.end(), w.family);
    if (w.generated() && it != families.end()) {
      strata[static_cast<std::size_t>(it - families.begin())].push_back(w.name);
    } else {
      strata.push_back({w.name});
      families.push_back(w.family);
    }
  }
  return strata;
}

std::vector<const CellResult*> SweepStatistics::Complete(const std::string& world, const std::string& mode) const {
  std::vector<const CellResult*> out;
  for (const CellResult& r : results_) {
    if (r.cell.world == world && r.cell.mode == mode && r.state == CellState::kComplete) out.push_back(&r);
  }
  return out;
}

int SweepStatistics::IncompleteCells(const std::string& world, const std::string& mode) const {
  int n = 0;
  for (const std::string& w : WorldsOf(world)) {
    for (const CellResult& r : results_) {
      if (r.cell.world == w && r.cell.mode == mode && r.state != CellState::kComplete) ++n;
    }
  }
  return n;
}

stats::BootstrapOptions SweepStatistics::OptionsFor(const std::string& label) const {
  stats::BootstrapOptions o = bootstrap_;
  Fnv1a64 h;
  h.Add(label.data(), label.size());
  o.seed = MixSeed(bootstrap_.seed, h.value());
  return o;
}

Estimate SweepStatistics::EstimateOf(const std::vector<stats::Stratum>& strata, const std::string& label) const {
  Estimate e;
  if (strata.empty()) return e;
  const std::vector<double> all = Pooled(strata);
  e.n = static_cast<int>(all.size());
  e.median = stats::Median(all);
  const stats::Interval ci = stats::StratifiedBootstrap(strata, PooledIqm, OptionsFor(label));
  e.iqm = ci.estimate;
  e.ci_lower = ci.lower;
  e.ci_upper = ci.upper;
  return e;
}

std::vector<stats::Stratum> SweepStatistics::PerSeed(
    const std::string& world, const std::string& mode,
    const std::function<stats::Sample(const CellResult&)>& sample) const {
  std::vector<stats::Stratum> strata;
  for (const std::vector<std::string>& group : StrataOf(world)) {
    stats::Stratum s;
    for (const std::string& w : group) {
      for (const CellResult* r : Complete(w, mode)) {
        stats::Sample x = sample(*r);
        if (!x.empty()) s.push_back(std::move(x));
      }
    }
    if (!s.empty()) strata.push_back(std::move(s));
  }
  return strata;
}

Estimate SweepStatistics::EvalMetricOf(const std::string& scope, const std::string& metric) const {
  const std::size_t k = EvalMetricIndex(metric);
  const auto strata = PerSeed(scope, kEvalModeName, [&](const CellResult& r) {
    const bool defined = k < r.eval.metrics.size() && r.eval.metrics[k].has_value();
    return defined ? stats::Sample{*r.eval.metrics[k]} : stats::Sample{};
  });
  return EstimateOf(strata, fmt::format("eval/{}/{}", metric, scope));
}

Estimate SweepStatistics::TimeAt(const std::string& world, const std::string& mode, int run) const {
  if (world == "all") throw std::invalid_argument("times do not pool over worlds");
  const auto strata = PerSeed(world, mode, [&](const CellResult& r) {
    return run <= static_cast<int>(r.times_s.size()) ? stats::Sample{r.times_s[run - 1]} : stats::Sample{};
  });
  return EstimateOf(strata, fmt::format("time_s/{}/{}/{}", world, mode, run));
}

Estimate SweepStatistics::RatioToRun1(const std::string& world, const std::string& mode, int run) const {
  const auto strata = PerSeed(world, mode, [&](const CellResult& r) {
    if (run > static_cast<int>(r.times_s.size()) || !(r.times_s[0] > 0.0)) return stats::Sample{};
    return stats::Sample{r.times_s[run - 1] / r.times_s[0]};
  });
  return EstimateOf(strata, fmt::format("ratio_to_run1/{}/{}/{}", world, mode, run));
}

Rate SweepStatistics::ReachedGoalRate(const std::string& world, const std::string& mode, int run) const {
  const auto strata = PerSeed(world, mode, [&](const CellResult& r) {
    stats::Sample x;  // one 0/1 a run: every run (run 0) or just run `run`
    for (std::size_t k = 0; k < r.reached.size(); ++k) {
      if (run == 0 || static_cast<int>(k) + 1 == run) x.push_back(r.reached[k] ? 1.0 : 0.0);
    }
    return x;
  });
  Rate rate;
  if (strata.empty()) return rate;
  rate.n = static_cast<int>(Pooled(strata).size());
  const stats::Interval ci =
      stats::StratifiedBootstrap(strata, PooledMean, OptionsFor(fmt::format("reached/{}/{}/{}", world, mode, run)));
  rate.value = ci.estimate;
  rate.ci_lower = ci.lower;
  rate.ci_upper = ci.upper;
  return rate;
}

ModeComparison SweepStatistics::Compare(const std::string& world, const std::string& mode,
                                        const std::string& baseline, int run) const {
  ModeComparison c;
  c.world = world;
  c.mode = mode;
  c.baseline = baseline;
  c.run = run;
  std::vector<stats::Stratum> ratios, poi;
  for (const std::vector<std::string>& group : StrataOf(world)) {
    stats::Stratum mode_times, base_times, ratio;
    for (const std::string& w : group) {  // paired by world and seed
      std::map<int, double> base_by_seed;
      for (const CellResult* r : Complete(w, baseline)) {
        if (run > static_cast<int>(r->times_s.size())) continue;
        base_by_seed[r->cell.seed] = r->times_s[run - 1];
        base_times.push_back({r->times_s[run - 1]});
      }
      for (const CellResult* r : Complete(w, mode)) {
        if (run > static_cast<int>(r->times_s.size())) continue;
        const double t = r->times_s[run - 1];
        mode_times.push_back({t});
        const auto b = base_by_seed.find(r->cell.seed);
        if (b != base_by_seed.end() && b->second > 0.0) ratio.push_back({t / b->second});
      }
    }
    c.paired_seeds += static_cast<int>(ratio.size());
    ratios.push_back(std::move(ratio));
    if (!mode_times.empty() && !base_times.empty()) {
      poi.push_back(std::move(mode_times));
      poi.push_back(std::move(base_times));
    }
  }
  RemoveEmpty(ratios);
  const std::string label = fmt::format("{}/{}/{}/{}", world, mode, baseline, run);
  c.time_ratio = EstimateOf(ratios, "time_ratio/" + label);
  if (!poi.empty()) {
    const stats::Interval ci = stats::StratifiedBootstrap(poi, MeanProbabilityOfImprovement, OptionsFor("poi/" + label));
    c.probability_of_improvement = {static_cast<int>(poi.size() / 2), ci.estimate, ci.lower, ci.upper};
  }
  return c;
}

}  // namespace lagr::tools
