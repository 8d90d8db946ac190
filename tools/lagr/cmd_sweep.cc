// `lagr sweep EXPERIMENT.yaml --out DIR [--jobs N] [--timeout-s S] [--slurm [--cpus-per-task C]] [--collect]`
// Many courses: every world x mode x seed of an experiment file as its own
// `lagr course` process (each world x seed one `lagr eval` for an experiment
// of task eval), resumable, then the summary with its statistics and
// the experiment's expectations (docs/experiments.md). `--slurm` writes a job
// array instead of running; `--collect` only summarizes what is there.
// `lagr sweep-cell DIR INDEX [--timeout-s S]`: one cell of DIR/cells.tsv, run
// as a local sweep runs it (what each Slurm array task runs).
#include <algorithm>
#include <filesystem>

#include <fmt/format.h>

#include "sim/render/auto_exposure.h"
#include "sim/world/world_loader.h"
#include "tools/common/atomic_file.h"
#include "tools/common/config_error.h"
#include "tools/course/lighting_option.h"
#include "tools/eval/evaluation.h"
#include "tools/generate/world_yaml.h"
#include "tools/lagr/command_registry.h"
#include "tools/sweep/eval_metrics.h"
#include "tools/sweep/cell_process.h"
#include "tools/sweep/cell_scheduler.h"
#include "tools/sweep/experiment.h"
#include "tools/sweep/slurm_script.h"
#include "tools/sweep/sweep_summary.h"
#include "vehicle/onboard/learning_components.h"

namespace lagr::tools {
namespace {

namespace fs = std::filesystem;

std::string Interval(const Estimate& e, int digits) {
  if (e.n == 0) return "-";
  return fmt::format("{:.{}f} [{:.{}f}, {:.{}f}]", e.iqm, digits, e.ci_lower, digits, e.ci_upper, digits);
}

void PrintFiles(const SweepSummary& s, const std::string& out) {
  for (const ExpectationResult& r : s.expectations) fmt::print("expect {}\n", r.message);
  fmt::print("summary: {0}/summary.html, {0}/summary.json, {0}/summary.csv{1}\n", out,
             s.expectations.empty() ? "" : fmt::format(", {}/junit.xml", out));
}

// Task eval: a line a world group, its points and a few metrics' IQM [95 % CI].
void PrintEvalSummary(const SweepSummary& s, const std::string& out) {
  const std::vector<std::string> shown = {"percent_correct", "beyond_stereo_percent_correct", "obstacle_recall",
                                          "balanced_accuracy"};
  std::size_t group_w = 12;
  for (const EvalGroupSummary& g : s.eval_groups) group_w = std::max(group_w, g.group.size());
  fmt::print("{:<{}} {:>7} {:>9} {:>9}", "group", group_w, "cells", "points", "obstacle");
  for (const std::string& m : shown) fmt::print("  {:>30}", m);
  fmt::print("\n");
  for (const EvalGroupSummary& g : s.eval_groups) {
    fmt::print("{:<{}} {:>7} {:>9} {:>9}", g.group, group_w, fmt::format("{}/{}", g.complete, g.cells), g.points,
               g.obstacle_points);
    for (const std::string& m : shown) {
      const Estimate& e = g.metrics[EvalMetricIndex(m)];
      fmt::print("  {:>30}", Interval(e, 1));
    }
    fmt::print("\n");
  }
  PrintFiles(s, out);
}

void PrintSummary(const SweepSummary& s, const std::string& out) {
  fmt::print("sweep {}: {} cells, {} complete, {} failed, {} missing\n", s.experiment, s.cells, s.complete, s.failed,
             s.missing);
  if (s.task == ExperimentTask::kEval) return PrintEvalSummary(s, out);
  // Columns as wide as the longest world and mode name (generated worlds and
  // component presets are long).
  std::size_t world_w = 12, mode_w = 18;
  for (const GroupSummary& g : s.groups) {
    world_w = std::max(world_w, g.world.size());
    mode_w = std::max(mode_w, g.mode.size());
  }
  fmt::print("{:<{}} {:<{}} {:>7} {:>8}", "world", world_w, "mode", mode_w, "cells", "reached");
  for (int k = 1; k <= s.runs; ++k) fmt::print("  {:>24}", fmt::format("run {} IQM [95% CI] s", k));
  if (s.runs > 1) fmt::print("  {:>22}", fmt::format("run {} / run 1", s.runs));
  fmt::print("\n");
  for (const GroupSummary& g : s.groups) {
    fmt::print("{:<{}} {:<{}} {:>7} {:>8}", g.world, world_w, g.mode, mode_w, fmt::format("{}/{}", g.complete, g.cells),
               g.reached_goal_rate.n ? fmt::format("{:.2f}", g.reached_goal_rate.value) : "-");
    for (const RunSummary& r : g.runs) fmt::print("  {:>24}", Interval(r.time_s, 1));
    if (s.runs > 1) fmt::print("  {:>22}", Interval(g.last_over_first, 2));
    fmt::print("\n");
  }
  PrintFiles(s, out);
}

// course_options.lighting at every world, as each cell's course reads it: a
// solar time when the sun stands too low at a world's latitude stops the sweep
// here, naming the experiment's key, not in every cell of that world.
void CheckLightingAtEveryWorld(const Experiment& x) {
  if (x.course_lighting.empty()) return;
  for (const ExperimentWorld& w : x.worlds) {
    sim::World world;
    try {
      world = w.generated()
                  ? sim::LoadWorldFromString(generate::WorldYaml(generate::GenerateWorld(w.family, w.generator_seed)),
                                             w.name + ".yaml")
                  : sim::LoadWorld(sim::ResolveWorldPath(w.argument));
    } catch (const ConfigError&) {
      continue;  // a world that does not decode fails in its cells, as without lighting
    }
    ParseLightingOption(x.course_lighting, world.course, sim::kDefaultDayOfYear,
                        fmt::format("{}: course_options.lighting: world {}", x.course_lighting_location, w.name));
  }
}

CommandRun SetUpSweep(CLI::App& app) {
  struct Args {
    std::string experiment;
    std::string out;
    int jobs = 0;
    double timeout_s = 0.0;
    bool slurm = false;
    bool collect = false;
    bool quiet = false;
    int cpus_per_task = 2;
  };
  auto args = std::make_shared<Args>();
  app.add_option("experiment", args->experiment, "Experiment file (docs/experiments.md)")->required();
  app.add_option("--out", args->out, "Sweep folder: cells/, cells.tsv, summary.*")->required();
  app.add_option("--jobs", args->jobs,
                 fmt::format("Cells at once (default {}: cores / 2, a course keeps about two busy); with --slurm, "
                             "the job array's concurrency limit (default 16)",
                             DefaultSweepJobs()))
      ->check(CLI::Range(1, 1024));
  app.add_option("--timeout-s", args->timeout_s, "Wall-clock limit per cell (default: the file's timeout_s, or 3600)")
      ->check(CLI::PositiveNumber);
  app.add_flag("--slurm", args->slurm, "Write DIR/sweep.sbatch (a job array, one task a cell) instead of running");
  app.add_option("--cpus-per-task", args->cpus_per_task, "With --slurm: CPUs per array task (default 2)")
      ->check(CLI::Range(1, 256));
  app.add_flag("--collect", args->collect, "Run nothing: summarize the cells in DIR (after a Slurm array)");
  app.add_flag("--quiet", args->quiet, "No progress lines");
  return [args]() {
    if (args->slurm && args->collect) throw ConfigError("--slurm and --collect: choose one");
    Experiment x = LoadExperiment(args->experiment, onboard::OnboardPresetNames(), FeatureSettingNames(),
                                  sim::ExposureModeNames());
    CheckLightingAtEveryWorld(x);
    if (args->timeout_s > 0) x.timeout_s = args->timeout_s;
    const std::string out = args->out;
    const std::vector<SweepCell> cells = ExpandCells(x);
    RefuseStaleCells(out, cells);  // before anything in DIR changes
    fs::create_directories(out);
    WriteGeneratedWorlds(x, out);
    WriteFileAtomically(out + "/cells.tsv", std::string_view(CellsTsv(cells)));
    WriteFileAtomically(out + "/experiment.yaml", std::string_view(ReadFileToString(args->experiment)));
    if (args->slurm) {
      SlurmScriptOptions o;
      o.lagr_program = SelfExecutable();
      o.sweep_dir = fs::absolute(out).lexically_normal().string();
      if (o.sweep_dir.find_first_of(" \t\n'\"") != std::string::npos) {
        throw ConfigError(fmt::format("--out {}: a Slurm sweep folder's path cannot hold spaces or quotes", out));
      }
      o.job_name = "lagr-sweep-" + x.name;
      o.concurrency = args->jobs > 0 ? args->jobs : 16;
      o.cpus_per_task = args->cpus_per_task;
      o.timeout_s = x.timeout_s;
      SlurmScriptOptions carried = o;  // the cells that take their models from other cells: a second array
      carried.file_name = "sweep-carried.sbatch";
      carried.job_name = o.job_name + "-carried";
      for (const SweepCell& c : cells) {
        if (ReadCellState(out, c) == CellState::kComplete) continue;
        (c.models_source_dir.empty() ? o : carried).cells.push_back(c.index);
      }
      if (o.cells.empty() && carried.cells.empty()) {
        fmt::print("all {} cells are complete: collect with `lagr sweep {} --out {} --collect`\n", cells.size(),
                   args->experiment, out);
        return 0;
      }
      fs::create_directories(out + "/slurm");
      std::error_code ec;
      for (const SlurmScriptOptions* script : {&o, &carried}) {  // no stale script of a former call
        if (script->cells.empty()) fs::remove(out + "/" + script->file_name, ec);
      }
      if (!o.cells.empty()) {
        WriteFileAtomically(out + "/" + o.file_name, std::string_view(SlurmArrayScript(o)));
        fmt::print("wrote {0}/{1}: {2} of {3} cells, at most {4} at once ({0}/cells.tsv lists them).\n", out,
                   o.file_name, o.cells.size(), cells.size(), o.concurrency);
      }
      if (!carried.cells.empty()) {
        if (!o.cells.empty()) carried.after_file = o.file_name;
        WriteFileAtomically(out + "/" + carried.file_name, std::string_view(SlurmArrayScript(carried)));
        fmt::print("wrote {0}/{1}: {2} of {3} cells that start from other cells' models.\n", out, carried.file_name,
                   carried.cells.size(), cells.size());
      }
      if (o.cells.empty()) {
        fmt::print("submit: sbatch {}/{}\n", out, carried.file_name);
      } else if (carried.cells.empty()) {
        fmt::print("submit: sbatch {}/{}\n", out, o.file_name);
      } else {
        fmt::print("submit: jid=$(sbatch --parsable {0}/{1}) && sbatch --dependency=afterany:${{jid%%;*}} {0}/{2}\n",
                   out, o.file_name, carried.file_name);
      }
      fmt::print("then:   lagr sweep {} --out {} --collect\n", args->experiment, out);
      return 0;
    }
    if (!args->collect) {
      CellRunOptions o;
      o.lagr_program = SelfExecutable();
      o.jobs = args->jobs > 0 ? args->jobs : DefaultSweepJobs();
      o.timeout_s = x.timeout_s;
      o.progress = !args->quiet;
      RunCells(out, cells, o);
    }
    const SweepSummary summary = Summarize(SweepStatistics(x, ReadCellResults(out, cells)));
    WriteSweepSummary(summary, out);
    PrintSummary(summary, out);
    return SweepExitStatus(summary);
  };
}

CommandRun SetUpSweepCell(CLI::App& app) {
  struct Args {
    std::string dir;
    int index = 0;
    double timeout_s = 3600.0;
  };
  auto args = std::make_shared<Args>();
  app.add_option("dir", args->dir, "Sweep folder (holds cells.tsv)")->required();
  app.add_option("index", args->index, "The cell's index in cells.tsv (a Slurm array task's SLURM_ARRAY_TASK_ID)")
      ->required();
  app.add_option("--timeout-s", args->timeout_s, "Wall-clock limit (default 3600)")->check(CLI::PositiveNumber);
  return [args]() {
    const std::string tsv = args->dir + "/cells.tsv";
    const std::vector<SweepCell> cells = ParseCellsTsv(ReadFileToString(tsv), tsv);
    if (args->index < 0 || args->index >= static_cast<int>(cells.size())) {
      throw ConfigError(fmt::format("{}: no cell {} (it lists {})", tsv, args->index, cells.size()));
    }
    CellRunOptions o;
    o.lagr_program = SelfExecutable();
    o.timeout_s = args->timeout_s;
    const CellRunReport r = RunCells(args->dir, {cells[args->index]}, o);
    return r.failed > 0 ? 1 : 0;
  };
}

const bool kRegistered = RegisterCommand(
    {"sweep", "Run an experiment's courses (worlds x modes x seeds) in parallel or on Slurm; summarize and check",
     &SetUpSweep});
const bool kRegisteredCell = RegisterCommand(
    {"sweep-cell", "Run one cell of a sweep folder's cells.tsv (what a Slurm array task runs)", &SetUpSweepCell});

}  // namespace
}  // namespace lagr::tools
