// CourseRunner: `lagr course`. Runs a course several times (three by default)
// from the same start, headless, on the simulation clock. The loop is three
// parts that never reach into each other:
//   - the simulation (tools/course/course_simulation.h) steps the physics and
//     renders the cameras, producing the robot's input stream;
//   - the onboard stack (vehicle/onboard/onboard_stack.h) consumes the stream
//     and returns wheel commands at control ticks;
//   - the referee (tools/course/referee.h) judges each run from the truth, and
//     observers (tools/course/course_observer.h) record, trace, snapshot,
//     print progress and build the report beside it.
// What the robot learned (the learner's models, and with the memory component
// the world model and the driven paths) carries from run to run, so the
// per-run times show the learning.
// Ground truth is used only by the referee, the observers and, in oracle mode,
// to give the world model the true map.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "sim/render/auto_exposure.h"
#include "tools/course/course_observer.h"
#include "tools/course/course_results.h"
#include "tools/course/light_variant.h"
#include "vehicle/onboard/onboard_stack.h"

namespace lagr::tools {

struct CourseRunOptions {
  std::string world = "barrier";       // a path, or a name in worlds/
  int runs = 3;
  std::string out_dir;                 // default: out/<world name>-<mode>
  std::optional<uint64_t> seed;        // default: the world's course.seed
  onboard::OnboardMode mode = onboard::LearnMode();  // a preset or custom components (learning_components.h)
  std::string memory_path;             // load it if it exists, save after every run
  // Start run 1 with only the learner's models from this memory file (of any
  // course), an empty world model and no driven paths: learn here, drive there.
  std::string models_path;
  std::vector<int> no_stereo_runs;     // runs that navigate on learned models and memory alone
  std::string faults_path;             // a file of `faults:` (docs/faults.md), after the world's own
  std::string lighting;                // a lighting schedule in place of the world's (tools/course/lighting_option.h)
  // Whether every run casts shadows, in place of the world's `course.shadows`
  // and its schedule entries' (after `lighting`); nullopt: the world's.
  std::optional<bool> shadows;
  std::optional<sim::ExposureMode> exposure;  // overrides the vehicle file's `cameras.exposure`
  // Each camera tick also rendered under these lights (CourseSimulation),
  // for the observers (CameraTickView::light_ticks); the robot sees the course's own.
  std::vector<LightVariant> light_variants;
  bool record = false;                 // write DIR/robot_log.db
  bool trace = false;                  // write DIR/trace.csv: one row per control tick (docs/course.md)
  double snapshot_period_s = 0.0;      // > 0: DIR/snapshots/ every this many simulated seconds (docs/course.md)
  std::string vehicle_yaml;            // default: vehicle/lagr.yaml
  std::string planner_yaml;            // default: planner/planner.yaml
  std::optional<std::string> stereo_mode;  // "sgbm" or "ideal": overrides the vehicle file
  double control_period_s = 0.05;      // navigator rate
  double progress_period_s = 10.0;     // a progress line every this many simulated seconds
  // Renderer threads, each with its own GL context, sharing a tick's four eyes
  // (sim/render/parallel_stereo_renderer.h; one context draws at a time, and one
  // keeps llvmpipe busiest, since it draws all four eyes before reading any
  // back). Results do not depend on it.
  int render_threads = 1;
  bool progress = true;
  bool write_report = true;
  int operator_views_per_run = 2;      // frames of each run kept for the report
  // Observers besides the ones the options above turn on (evaluation hooks),
  // called after them; not owned, and must outlive RunCourse.
  std::vector<CourseObserver*> observers;
  // Testing only: at this time into this run the Bullet bodies' velocities are
  // made NaN (sim::PhysicsWorld::SetNanVelocityForTesting), as a diverged
  // solver would leave them, to check that the run ends with its failure recorded.
  struct PhysicsFault {
    int run = 1;
    double at_s = 0.0;
  };
  std::optional<PhysicsFault> physics_fault_for_testing;
  // The learner's options, replacing the vehicle file's (ablations); may be empty.
  std::function<void(perception::PerceptionOptions&)> adjust_perception;

  void Validate() const;  // throws ConfigError naming the option
};

struct CourseRunOutput {
  CourseResults results;
  std::string out_dir;
};

// Runs the course and writes DIR/results.json, results.csv, report.html (and
// the log with `record`). Throws ConfigError for bad input files and for a
// memory file another course holds. When the physics diverges (a NaN, a body
// flung off the terrain or beyond physical speeds) the run ends there with its
// RunResult::failure set, and the course goes on with the next run on a fresh
// physics world.
CourseRunOutput RunCourse(const CourseRunOptions& options);

}  // namespace lagr::tools
