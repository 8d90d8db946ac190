// CourseRunner: `lagr course`. Runs a course several times (three by default)
// from the same start, headless, on the simulation clock: Bullet physics and
// the non-camera sensors every physics step, the four cameras rendered at the
// camera rate, stereo and the learner on each camera tick, the navigator at
// the control rate. What the robot learned (the learner's models, the world
// model, the driven paths) carries from run to run, so the per-run times show
// the learning. A referee ends a run when the true position is within the
// goal tolerance, or at the time limit.
//
// Ground truth is used only here, by the referee and for the metrics (time in
// truly untraversable cells) and, in oracle mode, to give the world model the
// true map. Everything the robot receives passes through OnboardStack.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "sim/renderer.h"
#include "tools/course_results.h"
#include "tools/onboard_stack.h"

namespace lagr::tools {

// What the runner sees at each camera tick, for evaluation hooks (lagr eval):
// the frames the robot received, the left eyes' true labels, and the onboard
// stack right after it processed the frames.
struct CameraTickObservation {
  int run = 1;
  double t_s = 0.0;
  const std::vector<StereoFrame>* frames = nullptr;
  const std::vector<sim::RenderedView>* left_truth = nullptr;  // per pair: rgb, depth, labels
  const OnboardStack* stack = nullptr;
};

struct CourseRunOptions {
  std::string world = "barrier";       // a path, or a name in worlds/
  int runs = 3;
  std::string out_dir;                 // default: out/<world name>-<mode>
  std::optional<uint64_t> seed;        // default: the world's course.seed
  OnboardMode mode = OnboardMode::kLearn;
  std::string memory_path;             // load it if it exists, save after every run
  std::vector<int> no_stereo_runs;     // runs that navigate on learned models and memory alone
  bool record = false;                 // write DIR/robot_log.db
  bool trace = false;                  // write DIR/trace.csv: one row per control tick (docs/course.md)
  double snapshot_period_s = 0.0;      // > 0: DIR/snapshots/ every this many simulated seconds (docs/course.md)
  std::string vehicle_yaml;            // default: vehicle/lagr.yaml
  std::string planner_yaml;            // default: planner/planner.yaml
  std::optional<std::string> stereo_mode;  // "sgbm" or "ideal": overrides the vehicle file
  double control_period_s = 0.05;      // navigator rate
  double progress_period_s = 10.0;     // a progress line every this many simulated seconds
  // Renderer threads, each with its own GL context, sharing a tick's four eyes
  // (sim/parallel_stereo_renderer.h; one context draws at a time, and one
  // keeps llvmpipe busiest, since it draws all four eyes before reading any
  // back). Results do not depend on it.
  int render_threads = 1;
  bool progress = true;
  bool write_report = true;
  int operator_views_per_run = 2;      // frames of each run kept for the report
  // Called after every camera tick (evaluation); may be empty.
  std::function<void(const CameraTickObservation&)> on_camera_tick;
  // The learner's options, replacing the vehicle file's (ablations); may be empty.
  std::function<void(perception::PerceptionOptions&)> adjust_perception;

  void Validate() const;  // throws ConfigError naming the option
};

struct CourseRunOutput {
  CourseResults results;
  std::string out_dir;
};

// Runs the course and writes DIR/results.json, results.csv, report.html (and
// the log with `record`). Throws ConfigError for bad input files, and
// std::runtime_error when the physics diverges.
CourseRunOutput RunCourse(const CourseRunOptions& options);

}  // namespace lagr::tools
