#include "tools/course_runner.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include <fmt/format.h>
#include <unistd.h>

#include "planner/cost_map.h"
#include "planner/cost_map_image.h"
#include "sim/ground_truth.h"
#include "sim/heightfield.h"
#include "sim/parallel_stereo_renderer.h"
#include "sim/procedural_texture.h"
#include "sim/render_stereo.h"
#include "sim/renderer.h"
#include "sim/world_loader.h"
#include "tools/command_registry.h"
#include "tools/course_images.h"
#include "tools/course_report.h"
#include "tools/course_task_from_world.h"
#include "tools/robot_log.h"
#include "vehicle/camera_rig_config.h"
#include "vehicle/interface/atomic_file.h"
#include "vehicle/interface/config_error.h"
#include "vehicle/sensor_config.h"
#include "vehicle/simulated_robot.h"
#include "vehicle/vehicle_config.h"

namespace lagr::tools {
namespace {

using Clock = std::chrono::steady_clock;  // wall time: only for wall_s and the real-time factor

int StepsPer(double period_s, double step_s) {
  return std::max(1, static_cast<int>(std::lround(period_s / step_s)));
}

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

std::vector<uint8_t> ReadBytes(const std::string& path) {
  const std::string s = ReadFileToString(path);
  return {s.begin(), s.end()};
}

struct Recorder {
  std::unique_ptr<RobotLogWriter> writer;
  int run = 1;
  void Write(const LogPayload& p) {
    if (writer) writer->Write(run, p);
  }
};

// One control tick of DIR/trace.csv (columns: kTraceHeader).
constexpr const char* kTraceHeader =
    "run,t_s,x_m,y_m,yaw_deg,est_x_m,est_y_m,est_yaw_deg,left_mps,right_mps,status,reflex,replanned,reason\n";

void AppendTraceRow(std::string& trace, int run, double t_s, const Eigen::Isometry3d& X_WV_true,
                    const PoseEstimate& estimate, const planner::NavigatorOutput& out) {
  static constexpr const char* kReflex[] = {"", "bumper", "stall", "stuck"};
  const Eigen::Vector3d p = X_WV_true.translation();
  const Eigen::Vector3d e = estimate.X_WV.translation();
  const double yaw_deg = std::atan2(X_WV_true.linear()(1, 0), X_WV_true.linear()(0, 0)) * 180.0 / M_PI;
  std::string reason = out.replan.planned ? out.replan.reason : "";
  std::replace(reason.begin(), reason.end(), ',', ';');
  trace += fmt::format("{},{:.3f},{:.3f},{:.3f},{:.1f},{:.3f},{:.3f},{:.1f},{:.3f},{:.3f},{},{},{},{}\n", run, t_s, p.x(),
                       p.y(), yaw_deg, e.x(), e.y(), estimate.yaw_rad * 180.0 / M_PI, out.command.left_mps,
                       out.command.right_mps, planner::ToString(out.status),
                       kReflex[static_cast<int>(out.reflex_event)], out.replan.path_changed ? 1 : 0, reason);
}

// One snapshot (--snapshots): the cost map of the world model as it is now,
// with the current plan (magenta) and this run's driven path so far (cyan), and
// the operator view of this tick: DIR/snapshots/runR_tSSSS.S_{map,view}.png.
void WriteSnapshot(const std::string& out_dir, int run, double t_run_s, const std::vector<StereoFrame>& frames,
                   const OnboardStack& stack, const planner::CostMapOptions& cost_options,
                   const std::vector<Eigen::Vector2d>& driven_W_m) {
  const std::string dir = out_dir + "/snapshots";
  std::filesystem::create_directories(dir);
  const std::string stem = fmt::format("{}/run{}_t{:06.1f}", dir, run, t_run_s);
  const planner::CostMap cost_map = planner::CostMap::FromWorldModel(stack.world_model(), cost_options);
  const planner::Path driven{driven_W_m};
  const planner::Path* planned = stack.navigator() ? &stack.navigator()->planned_path() : nullptr;
  planner::WriteCostMapPng(stem + "_map.png", cost_map, planned, &driven);
  const std::vector<uint8_t> view =
      OperatorViewPng({frames[0].left, frames[1].left}, stack.learner().last_classifications());
  WriteFileAtomically(stem + "_view.png", std::span<const uint8_t>(view));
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
  if (stereo_mode && *stereo_mode != "sgbm" && *stereo_mode != "ideal") {
    throw ConfigError(fmt::format("--stereo '{}' is not one of sgbm, ideal", *stereo_mode));
  }
}

CourseRunOutput RunCourse(const CourseRunOptions& options) {
  options.Validate();
  const std::string world_path = sim::ResolveWorldPath(options.world);
  sim::World world = sim::LoadWorld(world_path);
  if (options.seed) world.course.seed = *options.seed;
  const uint64_t seed = world.course.seed;
  const std::string vehicle_yaml =
      options.vehicle_yaml.empty() ? SourceDir() + "/vehicle/lagr.yaml" : options.vehicle_yaml;
  const std::string planner_yaml =
      options.planner_yaml.empty() ? SourceDir() + "/planner/planner.yaml" : options.planner_yaml;
  const std::string out_dir =
      options.out_dir.empty() ? fmt::format("out/{}-{}", world.name, ToString(options.mode)) : options.out_dir;
  std::filesystem::create_directories(out_dir);

  const sim::Heightfield heightfield = sim::Heightfield::Build(world);
  const sim::TrueMap truth = sim::TrueMap::Build(world, heightfield);
  const vehicle::VehicleConfig vehicle_config = vehicle::VehicleConfig::LoadFile(vehicle_yaml);
  const vehicle::SensorConfig sensor_config = vehicle::SensorConfig::LoadFile(vehicle_yaml);
  const vehicle::CameraRigConfig rig = vehicle::CameraRigConfig::LoadFile(vehicle_yaml);
  OnboardConfig onboard_config = OnboardConfig::Load(vehicle_yaml, planner_yaml);
  if (options.adjust_perception) {
    options.adjust_perception(onboard_config.perception);
    onboard_config.perception.Validate();
  }
  if (options.stereo_mode) {
    onboard_config.stereo.mode =
        *options.stereo_mode == "ideal" ? perception::StereoMode::kIdeal : perception::StereoMode::kSgbm;
  }
  const bool ideal_depth = onboard_config.stereo.mode == perception::StereoMode::kIdeal;

  vehicle::SimulatedRobot robot(world, heightfield, vehicle_config, sensor_config, seed);
  const CourseTask task = CourseTaskFromWorld(world, robot.CourseStartPose(), seed);
  OnboardStack stack(onboard_config, task, options.mode);
  if (!options.memory_path.empty() && std::filesystem::exists(options.memory_path)) {
    stack.LoadMemory(planner::LoadMemoryFile(options.memory_path, onboard_config.planner.world_model));
  }
  if (options.mode == OnboardMode::kOracle) FillWorldModelFromTruth(stack.world_model(), truth);

  // The oracle needs no cameras: it plans on the true map.
  std::unique_ptr<sim::ParallelStereoRenderer> renderer;
  if (options.mode != OnboardMode::kOracle) {
    renderer = std::make_unique<sim::ParallelStereoRenderer>(world, heightfield, options.render_threads);
  }
  const sim::CameraNoise noise{rig.noise_sigma, rig.exposure_gain};
  const std::array<StereoPairModel, 2> pair_models = {rig.PairModel(0), rig.PairModel(1)};

  Recorder recorder;
  if (options.record) {
    recorder.writer = std::make_unique<RobotLogWriter>(out_dir + "/robot_log.db");
    recorder.writer->SetMetadata("world", world.name);
    recorder.writer->SetMetadata("world_path", world_path);
    recorder.writer->SetMetadata("seed", std::to_string(seed));
    recorder.writer->SetMetadata("mode", ToString(options.mode));
    recorder.writer->SetMetadata("vehicle_yaml", ReadFileToString(vehicle_yaml));
    recorder.writer->SetMetadata("planner_yaml", ReadFileToString(planner_yaml));
    recorder.writer->SetMetadata("stereo_mode", ideal_depth ? "ideal" : "sgbm");
    std::string no_stereo;
    for (int r : options.no_stereo_runs) no_stereo += (no_stereo.empty() ? "" : ",") + std::to_string(r);
    recorder.writer->SetMetadata("no_stereo_runs", no_stereo);
    std::string start;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) start += fmt::format("{}{:a}", start.empty() ? "" : ",", task.X_WV_start.matrix()(r, c));
    recorder.writer->SetMetadata("start_pose", start);
  }

  CourseRunOutput output;
  output.out_dir = out_dir;
  CourseResults& results = output.results;
  results.world = world.name;
  results.world_path = world_path;
  results.mode = ToString(options.mode);
  results.seed = seed;
  results.no_stereo_runs = options.no_stereo_runs;
  results.straight_line_m = (world.course.goal_m - world.course.start_m).norm();

  CourseReportInputs report;
  const bool tty = isatty(fileno(stderr)) != 0;
  const int camera_steps = StepsPer(rig.period_s(), robot.step_s());
  const int control_steps = StepsPer(options.control_period_s, robot.step_s());
  const int progress_steps = StepsPer(options.progress_period_s, robot.step_s());
  int frame_index = 0;
  std::string trace = kTraceHeader;

  for (int run = 1; run <= options.runs; ++run) {
    if (run > 1) robot.Reset(task.X_WV_start);
    recorder.run = run;
    const bool stereo_on = std::find(options.no_stereo_runs.begin(), options.no_stereo_runs.end(), run) ==
                           options.no_stereo_runs.end();
    const double t0_s = robot.time_s();
    stack.BeginRun(run, t0_s, stereo_on);
    if (recorder.writer) recorder.writer->SetMetadata(fmt::format("run_{}_start_t_s", run), fmt::format("{:a}", t0_s));
    RunResult rr;
    rr.run = run;
    const auto wall_start = Clock::now();
    WheelCommand command{t0_s, 0.0, 0.0};
    bool bumper_was_pressed = false;
    Eigen::Vector2d last_xy = robot.true_pose().translation().head<2>();
    rr.driven_path_W_m.push_back(last_xy);
    const int64_t max_steps = static_cast<int64_t>(std::ceil(task.time_limit_s / robot.step_s()));
    // Operator-view candidates (for the report only) every 5 s of the run; the
    // report gets a few, evenly spread over however long the run turns out to be.
    const int view_every = StepsPer(5.0, rig.period_s());
    std::vector<ReportImage> run_views;
    const int snapshot_every = options.snapshot_period_s > 0.0 ? StepsPer(options.snapshot_period_s, rig.period_s()) : 0;
    int run_frames = 0;
    for (int64_t step = 1; step <= max_steps; ++step) {
      const vehicle::RobotStepResult s = robot.Step(command);
      if (!s.ok) throw std::runtime_error(fmt::format("run {}: {}", run, s.error));
      const double t_s = s.t_s;
      if (s.imu) { stack.OnImu(*s.imu); recorder.Write(*s.imu); }
      if (s.encoders) { stack.OnEncoders(*s.encoders); recorder.Write(*s.encoders); }
      if (s.gps) { stack.OnGps(*s.gps); recorder.Write(*s.gps); }
      if (s.ir) { stack.OnIr(*s.ir); recorder.Write(*s.ir); }
      if (s.bumper) {
        stack.OnBumper(*s.bumper);
        recorder.Write(*s.bumper);
        if (s.bumper->pressed && !bumper_was_pressed) ++rr.bumper_hits;
        bumper_was_pressed = s.bumper->pressed;
      }
      if (s.motors) { stack.OnMotor(*s.motors); recorder.Write(*s.motors); }

      if (renderer && step % camera_steps == 0) {
        const Eigen::Isometry3d X_WV = robot.true_pose();
        std::array<uint64_t, 2> noise_seeds;
        for (int p = 0; p < 2; ++p)
          noise_seeds[p] = sim::MixSeed(seed, (static_cast<uint64_t>(run) << 40) + frame_index * 2 + p);
        const bool with_truth = static_cast<bool>(options.on_camera_tick);
        std::vector<sim::StereoRenderResult> rendered =
            renderer->Render(X_WV, pair_models, t_s, noise, noise_seeds, with_truth, ideal_depth);
        std::vector<StereoFrame> frames;
        std::vector<sim::RenderedView> left_truth;
        for (sim::StereoRenderResult& r : rendered) {
          frames.push_back(std::move(r.frame));
          if (with_truth) left_truth.push_back(std::move(r.left_truth));
        }
        ++frame_index;
        for (const auto& f : frames) recorder.Write(f);
        stack.OnStereoFrames(frames);
        if (options.on_camera_tick) options.on_camera_tick({run, t_s, &frames, &left_truth, &stack});
        ++run_frames;
        if (snapshot_every > 0 && run_frames % snapshot_every == 0)
          WriteSnapshot(out_dir, run, t_s - t0_s, frames, stack, onboard_config.planner.cost_map, rr.driven_path_W_m);
        if (options.write_report && options.operator_views_per_run > 0 && options.mode == OnboardMode::kLearn &&
            run_frames % view_every == 0) {
          run_views.push_back(
              {fmt::format("run {}, t = {:.1f} s", run, t_s - t0_s),
               "left pair (looks right) | right pair (looks left); below: green = learned GROUND, red = OBSTACLE, "
               "paler beyond stereo range",
               OperatorViewPng({frames[0].left, frames[1].left}, stack.learner().last_classifications())});
        }
      }

      const Eigen::Vector2d xy = robot.true_pose().translation().head<2>();
      rr.path_length_m += (xy - last_xy).norm();
      last_xy = xy;
      if (truth.TrueClassAt(xy.x(), xy.y()) == sim::TrueClass::kObstacle) rr.time_in_untraversable_s += robot.step_s();
      if (step % 24 == 0) rr.driven_path_W_m.push_back(xy);

      const double to_goal_m = (xy - task.goal_W_m).norm();
      if (to_goal_m <= task.goal_tolerance_m) {  // the referee: the true position is at the goal
        rr.reached_goal = true;
        rr.time_s = t_s - t0_s;
        break;
      }
      if (step % control_steps == 0) {
        const planner::NavigatorOutput out = stack.StepNavigator(t_s);
        command = out.command;
        command.t_s = t_s;
        recorder.Write(command);
        recorder.Write(stack.pose_estimate());
        if (out.status == planner::NavigatorStatus::kReachedGoal || out.status == planner::NavigatorStatus::kTimedOut) {
          rr.time_s = t_s - t0_s;  // the robot stopped, believing it arrived (or gave up): the run ends
          break;
        }
        if (out.reflex_event == planner::ReflexEvent::kStuck || out.reflex_event == planner::ReflexEvent::kStall) {
          ++rr.stalls;
        }
        if (options.trace) AppendTraceRow(trace, run, t_s - t0_s, robot.true_pose(), stack.pose_estimate(), out);
      }
      if (options.progress && step % progress_steps == 0) {
        const double wall = std::chrono::duration<double>(Clock::now() - wall_start).count();
        fmt::print(stderr, "{}run {}/{}  t = {:6.1f} s  to goal {:5.1f} m  bumper hits {}  {:5.1f}x real time{}",
                   tty ? "\r" : "", run, options.runs, t_s - t0_s, to_goal_m, rr.bumper_hits,
                   (t_s - t0_s) / std::max(wall, 1e-9), tty ? "   " : "\n");
        std::fflush(stderr);
      }
      rr.time_s = t_s - t0_s;
    }
    rr.driven_path_W_m.push_back(last_xy);
    const int n_views = static_cast<int>(run_views.size()), want = options.operator_views_per_run;
    for (int k = 0; k < std::min(n_views, want); ++k) {
      const int i = n_views <= want ? k : static_cast<int>(static_cast<int64_t>(k + 1) * n_views / (want + 1));
      report.operator_views.push_back(std::move(run_views[static_cast<std::size_t>(i)]));
    }
    stack.EndRun();
    if (options.trace) WriteFileAtomically(out_dir + "/trace.csv", std::string_view(trace));  // whole after each run
    rr.wall_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
    rr.realtime_factor = rr.time_s / std::max(rr.wall_s, 1e-9);
    if (const planner::Navigator* nav = stack.navigator()) {
      rr.plans = nav->replanner().plan_count();
      rr.plan_failures = nav->replanner().failure_count();
    }
    rr.models = stack.learner().library().prime_count();
    if (options.progress) {
      fmt::print(stderr, "{}run {}/{}: {} in {:.1f} s, path {:.1f} m, bumper hits {}, {:.1f}x real time\n",
                 tty ? "\r" : "", run, options.runs, rr.reached_goal ? "reached the goal" : "did NOT reach the goal",
                 rr.time_s, rr.path_length_m, rr.bumper_hits, rr.realtime_factor);
    }
    results.runs.push_back(rr);
    if (!options.memory_path.empty()) planner::SaveMemoryFile(options.memory_path, stack.SaveMemory());
  }
  results.output_digest = fmt::format("{:016x}", stack.output_digest());
  if (recorder.writer) {
    recorder.writer->SetMetadata("runs", std::to_string(options.runs));
    recorder.writer->SetMetadata("learner_output_digest", results.output_digest);
    recorder.writer->Close();
  }
  WriteCourseResults(results, out_dir);

  if (options.write_report) {
    report.results = results;
    std::vector<std::vector<Eigen::Vector2d>> paths;
    for (const auto& r : results.runs) paths.push_back(r.driven_path_W_m);
    report.maps.push_back({"True map", "driven paths: run 1 blue, run 2 magenta, run 3 yellow; start white, goal gold",
                           DrawPathsOnTrueMap(truth, world, paths, 2)});
    const planner::CostMap cost_map =
        planner::CostMap::FromWorldModel(stack.world_model(), onboard_config.planner.cost_map);
    const std::string cost_png = out_dir + "/world_model.png";
    planner::Path last_driven;
    if (!stack.driven_paths().empty()) last_driven = stack.driven_paths().back();
    const planner::Path* planned = stack.navigator() ? &stack.navigator()->planned_path() : nullptr;
    planner::WriteCostMapPng(cost_png, cost_map, planned, &last_driven);
    report.maps.push_back({"Learned world model", "cost after the last run; magenta: last plan, cyan: last driven path",
                           ReadBytes(cost_png)});
    for (const perception::Model& m : stack.learner().library().models()) {
      ReportModel rm;
      rm.id = m.id;
      rm.label_type = m.appearance.obstacle > m.appearance.ground ? "OBSTACLE" : "GROUND";
      rm.obstacle_probability = m.ObstacleProbability();
      rm.points = static_cast<int64_t>(m.associated_points);
      rm.shadow = m.shadow;
      const auto& h = m.normalized.h;
      rm.rg_hist.assign(h[perception::kRg].begin(), h[perception::kRg].end());
      rm.gb_hist.assign(h[perception::kGb].begin(), h[perception::kGb].end());
      rm.intensity_hist.assign(h[perception::kIntensity].begin(), h[perception::kIntensity].end());
      rm.lbp_hist.assign(h[perception::kLbp].begin(), h[perception::kLbp].end());
      rm.contrast = m.normalized.contrast;
      report.models.push_back(rm);
    }
    WriteFileAtomically(out_dir + "/report.html", std::string_view(RenderCourseReportHtml(report)));
  }
  return output;
}

}  // namespace lagr::tools
