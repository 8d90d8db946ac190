// `lagr course [WORLD] [--runs 3] [--out DIR] [--seed N] [--mode PRESET | --components LIST]
//              [--memory FILE] [--models FILE] [--no-stereo RUNS] [--record] [--trace] [--snapshots PERIOD_S]
//              [--stereo sgbm|ideal] [--faults FILE] [--lighting SPEC] [--shadows on|off]
//              [--exposure fixed|auto]`
// The main job: a course run three times from the same start, learning carried
// from run to run (tools/course/course_runner.h).
#include <fmt/format.h>
#include <fmt/ranges.h>

#include "tools/lagr/command_registry.h"
#include "tools/course/course_runner.h"

namespace lagr::tools {
namespace {

CommandRun SetUpCourse(CLI::App& app) {
  struct Args {
    CourseRunOptions options;
    std::string mode = "learn";
    std::string components;
    std::string stereo;
    std::string shadows;
    std::string exposure;
    uint64_t seed = 0;
  };
  auto args = std::make_shared<Args>();
  app.add_option("world", args->options.world, "World file or name in worlds/ (default: barrier)");
  app.add_option("--runs", args->options.runs, "Runs from the same start (default 3)");
  app.add_option("--out", args->options.out_dir, "Output folder (default out/WORLD-MODE)");
  auto* seed = app.add_option("--seed", args->seed, "Random seed (default: the world's course.seed)");
  std::string modes_help = "The learning components in force, by preset (default learn):";
  for (const onboard::OnboardPreset& p : onboard::OnboardPresets()) modes_help += fmt::format("\n  {}: {}", p.name, p.what);
  auto* mode = app.add_option("--mode", args->mode, modes_help)->check(CLI::IsMember(onboard::OnboardPresetNames()));
  app.add_option("--components", args->components,
                 "Exactly these components, comma-separated, instead of a preset: memory, appearance, far, probing, "
                 "experience, or none (the mode is named after the preset with these, or custom)")
      ->excludes(mode);
  app.add_option("--models", args->options.models_path,
                 "Start run 1 with this memory file's learner models (from any course), an empty world model and no "
                 "driven paths");
  app.add_option("--memory", args->options.memory_path,
                 "Memory file: loaded if it exists, saved after every run (world model, models, paths)");
  // One argument per --no-stereo, split at commas: "--no-stereo 2,3 WORLD" leaves WORLD to the positional.
  // A non-number is a CLI11 parse error; a run outside 1..runs is caught by CourseRunOptions::Validate.
  app.add_option("--no-stereo", args->options.no_stereo_runs,
                 "Runs without stereo, e.g. 2,3 (learned models and memory only)")
      ->delimiter(',')
      ->allow_extra_args(false);
  app.add_option("--lighting", args->options.lighting,
                 "Light of each run, in place of the world's course.lighting: HH:MM (solar time) or AZ/EL (deg) per "
                 "run, separated by commas, e.g. 09:00,15:00 (docs/worlds.md)");
  app.add_option("--shadows", args->shadows,
                 "on or off: whether every run casts shadows, in place of the world's course.shadows and its "
                 "lighting entries' (docs/worlds.md)")
      ->check(CLI::IsMember({"on", "off"}));
  app.add_option("--exposure", args->exposure,
                 fmt::format("{}: the cameras' exposure mode, overriding the vehicle file's cameras.exposure "
                             "(docs/cameras.md)", fmt::join(sim::ExposureModeNames(), " or ")))
      ->check(CLI::IsMember(sim::ExposureModeNames()));
  app.add_option("--faults", args->options.faults_path,
                 "A file of sensor faults (a `faults:` list, docs/faults.md), added to the world file's own");
  app.add_flag("--record", args->options.record, "Write DIR/robot_log.db (see docs/logs.md)");
  app.add_flag("--trace", args->options.trace,
               "Write DIR/trace.csv: per control tick the true and estimated pose, the command, reflexes, replans");
  app.add_option("--snapshots", args->options.snapshot_period_s,
                 "Every PERIOD_S simulated seconds write DIR/snapshots/: the world model's cost map with the plan "
                 "and the operator view (default 0: off)");
  app.add_option("--stereo", args->stereo, "sgbm (default) or ideal range, overriding vehicle/lagr.yaml")
      ->check(CLI::IsMember({"sgbm", "ideal"}));
  app.add_option("--vehicle", args->options.vehicle_yaml, "Vehicle file (default vehicle/lagr.yaml)");
  app.add_option("--planner", args->options.planner_yaml, "Planner file (default planner/planner.yaml)");
  app.add_option("--render-threads", args->options.render_threads,
                 "Renderer threads (GL contexts) sharing a tick's eyes (default 1, the fastest); results do not depend on it");
  app.add_flag("--no-report", [args](int64_t) { args->options.write_report = false; }, "Skip report.html");
  app.add_flag("--quiet", [args](int64_t) { args->options.progress = false; }, "No progress lines");
  return [args, seed]() {
    CourseRunOptions o = args->options;
    o.mode = args->components.empty()
                 ? onboard::ParseOnboardMode(args->mode)
                 : onboard::OnboardMode::WithComponents(onboard::LearningComponents::Parse(args->components));
    if (seed->count() > 0) o.seed = args->seed;
    if (!args->stereo.empty()) o.stereo_mode = args->stereo;
    if (!args->shadows.empty()) o.shadows = args->shadows == "on";
    for (const auto& [name, mode] : sim::ExposureModeChoices()) {
      if (name == args->exposure) o.exposure = mode;
    }
    const CourseRunOutput out = RunCourse(o);
    const CourseResults& r = out.results;
    fmt::print("course {} ({} mode, seed {}): straight line {:.1f} m\n", r.world, r.mode, r.seed, r.straight_line_m);
    fmt::print("components: {}\n", r.components.ToString());
    if (!r.models_path.empty()) fmt::print("run 1 starts with {} learner models from {}\n", r.start_models, r.models_path);
    fmt::print("{:>4} {:>8} {:>9} {:>9} {:>7} {:>7} {:>9} {:>7}\n", "run", "reached", "time_s", "path_m", "bumper",
               "stalls", "wall_s", "RTF");
    for (const RunResult& run : r.runs) {
      fmt::print("{:>4} {:>8} {:>9.1f} {:>9.1f} {:>7} {:>7} {:>9.1f} {:>7.1f}\n", run.run,
                 run.reached_goal ? "yes" : "no", run.time_s, run.path_length_m, run.bumper_hits, run.stalls,
                 run.wall_s, run.realtime_factor);
    }
    for (int k = 2; k <= static_cast<int>(r.runs.size()); ++k) {
      if (auto q = r.RatioToRun1(k)) fmt::print("run {} / run 1 = {:.2f}\n", k, *q);
    }
    fmt::print("results: {0}/results.json, {0}/results.csv, report: {0}/report.html\n", out.out_dir);
    return 0;
  };
}

const bool kRegistered = RegisterCommand(
    {"course", "Run a course three times, learning carried over; write results and a report", &SetUpCourse});

}  // namespace
}  // namespace lagr::tools
