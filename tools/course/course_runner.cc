#include "tools/course/course_runner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>
#include <variant>

#include <fmt/format.h>

#include "planner/world_model/memory_file.h"
#include "sim/truth/ground_truth.h"
#include "sim/world/heightfield.h"
#include "sim/world/world_loader.h"
#include "tools/common/atomic_file.h"
#include "tools/common/build_info.h"
#include "tools/common/config_error.h"
#include "tools/common/data_dir.h"
#include "tools/common/file_lock.h"
#include "tools/course/course_simulation.h"
#include "tools/course/course_task_from_world.h"
#include "tools/course/lighting_option.h"
#include "tools/course/log_recorder.h"
#include "tools/course/progress_printer.h"
#include "tools/course/referee.h"
#include "tools/course/report_writer.h"
#include "tools/course/snapshot_writer.h"
#include "tools/course/trace_writer.h"
#include "vehicle/model/camera_rig_config.h"
#include "vehicle/model/sensor_config.h"
#include "vehicle/model/vehicle_config.h"

namespace lagr::tools {
namespace {

using Clock = std::chrono::steady_clock;  // wall time: only for wall_s and the real-time factor

// Gives the oracle's world model the true map: every cell observed as it
// truly is, with the weight of driven-over (ground) or bumper (obstacle) evidence.
void FillWorldModelFromTruth(planner::WorldModel& wm, const sim::TrueMap& truth) {
  const planner::GridGeometry& g = wm.geometry();
  for (int iy = 0; iy < g.height; ++iy) {
    for (int ix = 0; ix < g.width; ++ix) {
      const Eigen::Vector2d c = g.CenterOf(ix, iy);
      const bool obstacle = truth.TrueClassAt(c.x(), c.y()) == sim::TrueClass::kObstacle;
      wm.AddObservation(c, obstacle ? 1.0f : 0.0f,
                        obstacle ? EvidenceSource::kBumper : EvidenceSource::kDrivenOver);
    }
  }
}

}  // namespace

void CourseRunOptions::Validate() const {
  if (runs < 1 || runs > 100) throw ConfigError(fmt::format("--runs ({}) must be in [1, 100]", runs));
  for (int r : no_stereo_runs) {
    if (r < 1 || r > runs) throw ConfigError(fmt::format("--no-stereo: run {} is not in 1..{}", r, runs));
  }
  if (!(snapshot_period_s >= 0.0))
    throw ConfigError(fmt::format("--snapshots ({}) must be a period in seconds, >= 0", snapshot_period_s));
  if (render_threads < 1 || render_threads > 16)
    throw ConfigError(fmt::format("--render-threads ({}) must be in [1, 16]", render_threads));
  if (!(control_period_s > 0.0)) throw ConfigError(fmt::format("control period ({}) must be positive", control_period_s));
  if (!models_path.empty()) {
    if (!mode.components.learner_runs())
      throw ConfigError(fmt::format("--models: mode {} ({}) runs no learner to take the models", mode.name,
                                    mode.components.ToString()));
    if (!memory_path.empty() && std::filesystem::exists(memory_path))
      throw ConfigError(fmt::format("--models {} and an existing --memory {}: start from one of them", models_path,
                                    memory_path));
  }
  if (!light_variants.empty() && mode.oracle) {
    throw ConfigError(fmt::format("light variants: mode {} renders no camera images", mode.name));
  }
  if (stereo_mode && *stereo_mode != "sgbm" && *stereo_mode != "ideal") {
    throw ConfigError(fmt::format("--stereo '{}' is not one of sgbm, ideal", *stereo_mode));
  }
}

CourseRunOutput RunCourse(const CourseRunOptions& options) {
  options.Validate();
  // One course at a time per memory file, for the whole course: a second one
  // would read a memory the first is about to replace, and the last writer's
  // runs would silently drop the other's.
  std::optional<FileLock> memory_lock;
  if (!options.memory_path.empty()) {
    memory_lock = FileLock::TryLock(options.memory_path);
    if (!memory_lock) {
      throw ConfigError(fmt::format("{}: memory file in use by another lagr course (it holds the lock on {}); "
                                    "wait for it to finish or give another --memory",
                                    options.memory_path, options.memory_path + ".lock"));
    }
  }
  const std::string world_path = sim::ResolveWorldPath(options.world);
  sim::World world = sim::LoadWorld(world_path);
  if (options.seed) world.course.seed = *options.seed;
  if (!options.lighting.empty()) world.course.run_lighting = ParseLightingOption(options.lighting, world.course);
  if (options.shadows) {
    world.course.lighting.shadows = *options.shadows;
    for (sim::Lighting& l : world.course.run_lighting) l.shadows = *options.shadows;
  }
  const uint64_t seed = world.course.seed;
  const std::string vehicle_yaml = options.vehicle_yaml.empty() ? DataPath("vehicle/lagr.yaml") : options.vehicle_yaml;
  const std::string planner_yaml = options.planner_yaml.empty() ? DataPath("planner/planner.yaml") : options.planner_yaml;
  const std::string out_dir =
      options.out_dir.empty() ? fmt::format("out/{}-{}", world.name, ToString(options.mode)) : options.out_dir;
  CreateOutputDirectory(out_dir);

  const sim::Heightfield heightfield = sim::Heightfield::Build(world);
  const sim::TrueMap truth = sim::TrueMap::Build(world, heightfield);
  const vehicle::VehicleConfig vehicle_config = vehicle::VehicleConfig::LoadFile(vehicle_yaml);
  const vehicle::SensorConfig sensor_config = vehicle::SensorConfig::LoadFile(vehicle_yaml);
  vehicle::CameraRigConfig rig = vehicle::CameraRigConfig::LoadFile(vehicle_yaml);
  if (options.exposure) rig.exposure = *options.exposure;
  onboard::OnboardConfig onboard_config = onboard::OnboardConfig::Load(vehicle_yaml, planner_yaml);
  if (options.adjust_perception) {
    options.adjust_perception(onboard_config.perception);
    onboard_config.perception.Validate();
  }
  if (options.stereo_mode) {
    onboard_config.stereo.mode =
        *options.stereo_mode == "ideal" ? perception::StereoMode::kIdeal : perception::StereoMode::kSgbm;
  }
  const bool ideal_depth = onboard_config.stereo.mode == perception::StereoMode::kIdeal;
  // The sensor faults: the world file's, then --faults FILE's.
  vehicle::FaultSchedule faults = vehicle::FaultSchedule::LoadFromWorldFile(world_path);
  if (!options.faults_path.empty()) {
    for (vehicle::FaultSpec& f : vehicle::FaultSchedule::LoadFile(options.faults_path).faults) faults.faults.push_back(f);
    if (faults.faults.size() > static_cast<std::size_t>(vehicle::kMaxFaults))
      throw ConfigError(fmt::format("{}: faults: {} entries with the world's are too many: at most {}",
                                    options.faults_path, faults.faults.size(), vehicle::kMaxFaults));
  }

  // The oracle needs no cameras: it plans on the true map.
  CourseSimulation simulation(world, heightfield, vehicle_config, sensor_config, rig, seed,
                              {!options.mode.oracle, options.render_threads, ideal_depth, faults,
                               world.course.time_limit_s, options.light_variants});
  const CourseTask task = CourseTaskFromWorld(world, simulation.CourseStartPose(), seed);
  onboard::OnboardStack stack(onboard_config, task, options.mode);
  if (!options.memory_path.empty() && std::filesystem::exists(options.memory_path)) {
    try {
      stack.LoadMemory(planner::LoadMemoryFile(options.memory_path, onboard_config.planner.world_model));
    } catch (...) {
      RethrowNamingFile(options.memory_path);
    }
  }
  if (!options.models_path.empty()) {
    stack.LoadModels(planner::LoadMemoryFile(options.models_path, onboard_config.planner.world_model),
                     options.models_path);
  }
  // The models' identity, for the log and results.json (the file may be rewritten later).
  const std::string models_digest =
      options.models_path.empty() ? std::string() : fmt::format("{:016x}", stack.LearnerStateDigest());
  if (options.mode.oracle) FillWorldModelFromTruth(stack.world_model(), truth);

  // The observers, in the order they are called.
  std::vector<std::unique_ptr<CourseObserver>> owned;
  if (options.record) {
    owned.push_back(std::make_unique<LogRecorder>(
        out_dir + "/robot_log.db",
        LogRecorderSetup{world.name, options.mode, models_digest, task,
                         ReadFileToString(vehicle_yaml), ReadFileToString(planner_yaml), ideal_depth,
                         sim::ToString(rig.exposure)}));
  }
  if (options.trace) owned.push_back(std::make_unique<TraceWriter>(out_dir + "/trace.csv"));
  if (options.snapshot_period_s > 0.0) {
    owned.push_back(std::make_unique<SnapshotWriter>(out_dir, options.snapshot_period_s, rig.period_s(),
                                                     onboard_config.planner.cost_map));
  }
  if (options.progress) {
    owned.push_back(std::make_unique<ProgressPrinter>(options.runs, options.progress_period_s, simulation.step_s()));
  }
  if (options.write_report) {
    owned.push_back(std::make_unique<ReportWriter>(
        world, truth,
        ReportWriterSetup{out_dir, options.operator_views_per_run, 5.0, rig.period_s(),
                          options.mode.components.learner_runs(), onboard_config.planner.cost_map}));
  }
  std::vector<CourseObserver*> observers;
  for (const auto& o : owned) observers.push_back(o.get());
  observers.insert(observers.end(), options.observers.begin(), options.observers.end());
  const bool with_truth = std::any_of(observers.begin(), observers.end(),
                                      [](const CourseObserver* o) { return o->wants_camera_truth(); });

  const CourseStartView start{&task, &onboard_config, &options.mode, &stack};
  for (CourseObserver* o : observers) o->OnCourseStart(start);

  CourseRunOutput output;
  output.out_dir = out_dir;
  CourseResults& results = output.results;
  results.lagr_version = BuildVersion();
  results.lagr_commit = BuildCommit();
  results.world = world.name;
  results.world_path = world_path;
  results.mode = ToString(options.mode);
  results.components = options.mode.components;
  results.models_path = options.models_path;
  results.start_models = stack.learner().library().prime_count();
  results.models_digest = models_digest;
  results.seed = seed;
  results.no_stereo_runs = options.no_stereo_runs;
  results.straight_line_m = (world.course.goal_m - world.course.start_m).norm();
  results.time_limit_s = world.course.time_limit_s;
  results.faults = faults;
  results.faults_path = options.faults_path;
  results.camera_exposure = sim::ToString(rig.exposure);
  PoseErrorMeter pose_error;

  Referee referee(truth, task, simulation.step_s());
  const int control_steps = StepsPer(options.control_period_s, simulation.step_s());
  const int64_t max_steps = static_cast<int64_t>(std::ceil(task.time_limit_s / simulation.step_s()));
  std::vector<RobotInput> stream;  // what the robot receives during one physics step, in order
  // Feeds one message to the stack, then shows it to the observers.
  auto deliver = [&](int run, const RobotInput& input) {
    std::optional<planner::NavigatorOutput> out = stack.Receive(input);
    for (CourseObserver* o : observers) o->OnInput(run, input);
    return out;
  };

  for (int run = 1; run <= options.runs; ++run) {
    simulation.StartRun(run, task.X_WV_start);
    const bool stereo_on = std::find(options.no_stereo_runs.begin(), options.no_stereo_runs.end(), run) ==
                           options.no_stereo_runs.end();
    const double t0_s = simulation.time_s();
    deliver(run, RunStart{t0_s, run, stereo_on});
    referee.StartRun(run, t0_s, simulation.true_pose());
    pose_error.StartRun();
    const auto wall_start = Clock::now();
    WheelCommand command{t0_s, 0.0, 0.0};
    double t_s = t0_s;
    std::string failure;  // the physics diverged: the run ends here, the course goes on
    for (int64_t step = 1; step <= max_steps; ++step) {
      if (options.physics_fault_for_testing && options.physics_fault_for_testing->run == run &&
          simulation.time_s() - t0_s >= options.physics_fault_for_testing->at_s) {
        simulation.ProvokePhysicsFaultForTesting();
      }
      stream.clear();
      const SimulationStep s = simulation.Step(command, with_truth, stream);
      if (!s.ok) {
        failure = s.error;
        break;
      }
      t_s = s.t_s;
      for (const RobotInput& input : stream) {
        deliver(run, input);
        if (const auto* bumper = std::get_if<BumperState>(&input)) referee.OnBumper(*bumper);
        if (const auto* tick = std::get_if<CameraTick>(&input)) {
          const CameraTickView view{run, t_s - t0_s, tick, &s.left_truth, &stack, &referee.run(), &s.light_ticks};
          for (CourseObserver* o : observers) o->OnCameraTick(view);
        }
      }
      const Eigen::Isometry3d X_WV_true = simulation.true_pose();
      if (referee.OnStep(t_s, X_WV_true)) break;  // the true position is at the goal
      bool stopped = false;
      if (step % control_steps == 0) {
        const planner::NavigatorOutput out = *deliver(run, ControlTick{t_s});
        command = out.command;
        command.t_s = t_s;
        for (CourseObserver* o : observers) {
          o->OnOutput(run, command);
          o->OnOutput(run, stack.pose_estimate());
        }
        referee.OnNavigator(out);
        pose_error.Add(X_WV_true, stack.pose_estimate());
        const ControlTickView view{run, t_s - t0_s, &out, X_WV_true, &stack};
        for (CourseObserver* o : observers) o->OnControlTick(view);
        // The robot stopped, believing it arrived (or gave up, or tipped): the run ends.
        stopped = planner::Navigator::Ended(out.status);
      }
      const StepView view{run, t_s - t0_s, &referee.run(), referee.to_goal_m()};
      for (CourseObserver* o : observers) o->OnStep(view);
      if (stopped) break;
    }
    RunResult rr = referee.EndRun(t_s);
    rr.failure = failure;
    rr.lighting = world.course.LightingOfRun(run);
    deliver(run, RunEnd{t_s, run});
    rr.wall_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
    rr.realtime_factor = rr.time_s / std::max(rr.wall_s, 1e-9);
    if (const planner::Navigator* nav = stack.navigator()) {
      rr.plans = nav->replanner().plan_count();
      rr.plan_failures = nav->replanner().failure_count();
    }
    rr.models = stack.learner().library().prime_count();
    rr.pose_error = pose_error.Result();
    rr.sensor_health = stack.sensor_health();
    if (simulation.faults()) rr.faults_injected = simulation.faults()->Injected(t_s - t0_s);
    rr.output_digest = fmt::format("{:016x}", stack.output_digest());
    for (CourseObserver* o : observers) o->OnRunEnd(rr, stack);
    results.runs.push_back(rr);
    if (!options.memory_path.empty()) planner::SaveMemoryFile(options.memory_path, stack.SaveMemory());
  }
  results.output_digest = fmt::format("{:016x}", stack.output_digest());
  WriteCourseResults(results, out_dir);
  for (CourseObserver* o : observers) o->OnCourseEnd(results, stack);
  return output;
}

}  // namespace lagr::tools
