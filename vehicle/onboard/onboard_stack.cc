#include "vehicle/onboard/onboard_stack.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <type_traits>
#include <variant>

#include <fmt/format.h>

#include "tools/common/concurrent_for_each.h"
#include "tools/common/config_error.h"
#include "tools/common/yaml_map.h"
#include "vehicle/interface/vehicle_file.h"

namespace lagr::onboard {
namespace {

constexpr const char* kLearnerSection = "perception/learner_state";

// A range image with no range anywhere (a run with stereo turned off): the
// learner then classifies every window as beyond stereo (§3.2).
perception::RangeImage EmptyRange(const StereoFrame& frame, const Eigen::Isometry3d& X_WV) {
  perception::RangeImage r;
  r.t_s = frame.t_s;
  r.pair_index = frame.pair_index;
  r.width = frame.left.width;
  r.height = frame.left.height;
  r.X_WV = X_WV;
  r.X_VC = frame.model.X_VC;
  const std::size_t n = static_cast<std::size_t>(r.width) * r.height;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  r.points_V.assign(n, Eigen::Vector3f(nan, nan, nan));
  r.points_W.assign(n, Eigen::Vector3f(nan, nan, nan));
  r.state.assign(n, perception::RangeState::kNone);
  r.range_m.assign(n, nan);
  return r;
}

planner::GridGeometry MapGeometry(const CourseTask& task, const planner::WorldModelOptions& options) {
  return planner::GridGeometry::Covering(task.area_min_W_m, task.area_max_W_m, 0.0, options.resolution_m);
}

}  // namespace

OnboardConfig OnboardConfig::Load(const std::string& vehicle_yaml, const std::string& planner_yaml) {
  OnboardConfig c;
  YamlMap root = VehicleFile().Load(vehicle_yaml);
  c.robot = RobotCalibration::FromYaml(root).Believed(RobotDescription::FromYaml(root));
  c.pose_filter = perception::PoseFilterOptions::FromYaml(root);
  YamlMap perception = root.RequireMap("perception");
  c.perception = perception::DecodePerceptionOptions(perception);
  c.stereo = perception::StereoOptions::FromYaml(perception);
  c.planner = planner::PlannerOptions::LoadFile(planner_yaml);
  try {
    c.planner.CheckFor(c.robot);
  } catch (const ConfigError& e) {
    throw ConfigError(fmt::format("{}: {} (vehicle file {})", planner_yaml, e.what(), vehicle_yaml));
  }
  return c;
}

OnboardStack::OnboardStack(const OnboardConfig& config, const CourseTask& task, const OnboardMode& mode)
    : config_(config),
      task_(task),
      mode_(mode),
      map_geometry_(MapGeometry(task, config.planner.world_model)),
      filter_(std::make_unique<perception::PoseFilter>(config.pose_filter)),
      learner_(std::make_unique<perception::TraversabilityLearner>(config.perception, config.robot)),
      geometry_mapper_(std::make_unique<perception::StereoObstacleMapper>(config.perception, config.robot)),
      world_model_(std::make_unique<planner::WorldModel>(config.planner.world_model, map_geometry_)) {
  MarkGeofence();
}

void OnboardStack::MarkGeofence() {
  const planner::GridGeometry& g = world_model_->geometry();
  for (int iy = 0; iy < g.height; ++iy) {
    for (int ix = 0; ix < g.width; ++ix) {
      const Eigen::Vector2d c = g.CenterOf(ix, iy);
      const bool inside = c.x() >= task_.area_min_W_m.x() + task_.geofence_m &&
                          c.y() >= task_.area_min_W_m.y() + task_.geofence_m &&
                          c.x() <= task_.area_max_W_m.x() - task_.geofence_m &&
                          c.y() <= task_.area_max_W_m.y() - task_.geofence_m;
      if (!inside) world_model_->AddObservation(c, 1.0f, EvidenceSource::kBumper);
    }
  }
}

std::optional<planner::NavigatorOutput> OnboardStack::Receive(const RobotInput& input) {
  std::optional<planner::NavigatorOutput> out;
  if (!std::holds_alternative<CameraTick>(input)) latest_reading_t_s_ = std::max(latest_reading_t_s_, TimeOf(input));
  std::visit(
      [&](const auto& m) {
        using T = std::decay_t<decltype(m)>;
        if constexpr (std::is_same_v<T, RunStart>) {
          BeginRun(m);
        } else if constexpr (std::is_same_v<T, GpsFix>) {
          filter_->AddGps(m);
        } else if constexpr (std::is_same_v<T, ImuSample>) {
          filter_->AddImu(m);
        } else if constexpr (std::is_same_v<T, WheelEncoders>) {
          filter_->AddEncoders(m);
        } else if constexpr (std::is_same_v<T, IrRanges>) {
          ir_ = m;
        } else if constexpr (std::is_same_v<T, BumperState>) {
          bumper_ = m;
        } else if constexpr (std::is_same_v<T, MotorState>) {
          motor_ = m;
        } else if constexpr (std::is_same_v<T, CameraTick>) {
          OnCameraTick(m);
        } else if constexpr (std::is_same_v<T, ControlTick>) {
          out = StepNavigator(m.t_s);
        } else if constexpr (std::is_same_v<T, RunEnd>) {
          EndRun();
        }
      },
      input);
  return out;
}

void OnboardStack::BeginRun(const RunStart& start) {
  const int run = start.run;
  const double t_s = start.t_s;
  run_ = run;
  stereo_enabled_ = start.stereo_enabled;
  if (!mode_.components.memory && run > 1) {
    // No map memory between runs (the baseline's way); the learner keeps its
    // models, which are appearance, not places.
    world_model_ = std::make_unique<planner::WorldModel>(config_.planner.world_model, map_geometry_);
    MarkGeofence();
    driven_paths_.clear();
    if (mode_.components.learner_runs()) learner_->ForgetMap();
  }
  filter_ = std::make_unique<perception::PoseFilter>(config_.pose_filter);
  filter_->Initialize(t_s, task_.X_WV_start);
  planner::PlannerOptions options = config_.planner;
  // The course's goal circle; the navigator declares arrival only inside it by
  // a margin for its pose error (planner/driving/navigator.h), and the referee
  // judges the true position against the whole tolerance.
  options.navigator.goal_tolerance_m = task_.goal_tolerance_m;
  options.navigator.time_limit_s = task_.time_limit_s;
  // Without probing every stereo obstacle is lethal, as the baseline treats
  // it; only a learning system can find out that one is not
  // (planner/planning/cost_map.h).
  if (!mode_.components.probing) options.cost_map.probe_cost = 0.0;
  navigator_ = std::make_unique<planner::Navigator>(options, config_.robot, world_model_.get(), task_.goal_W_m,
                                                    task_.seed, t_s);
  pending_.clear();
  felt_hits_W_m_.clear();
  camera_health_ = SensorHealth{};
  latest_reading_t_s_ = t_s;
  newest_tick_t_s_ = -1.0;
  tick_period_s_ = 0.0;
  pose_history_.clear();
  ir_ = IrRanges{};
  bumper_ = BumperState{};
  motor_ = MotorState{};
}

void OnboardStack::OnCameraTick(const CameraTick& tick) {
  SensorHealth& h = camera_health_;
  ++h.camera_ticks;
  // Missing ticks: a gap in the stamps of more than one tick period; a late
  // tick arriving out of order fills one.
  if (newest_tick_t_s_ >= 0.0 && tick.t_s > newest_tick_t_s_) {
    const double gap_s = tick.t_s - newest_tick_t_s_;
    if (tick_period_s_ > 0.0 && gap_s > 1.5 * tick_period_s_) {
      h.camera_ticks_missing += static_cast<int>(std::lround(gap_s / tick_period_s_)) - 1;
    }
    tick_period_s_ = tick_period_s_ > 0.0 ? std::min(tick_period_s_, gap_s) : gap_s;
  } else if (newest_tick_t_s_ >= 0.0 && h.camera_ticks_missing > 0) {
    --h.camera_ticks_missing;
  }
  newest_tick_t_s_ = std::max(newest_tick_t_s_, tick.t_s);
  std::vector<bool> in_tick(pairs_seen_.size(), false);
  for (const StereoFrame& f : tick.frames) {
    if (f.pair_index < 0) continue;  // OnStereoFrames rejects it
    const auto k = static_cast<std::size_t>(f.pair_index);
    if (pairs_seen_.size() <= k) pairs_seen_.resize(k + 1, false);
    if (in_tick.size() <= k) in_tick.resize(k + 1, false);
    pairs_seen_[k] = true;
    in_tick[k] = true;
  }
  for (std::size_t k = 0; k < pairs_seen_.size(); ++k) h.pair_frames_missing += pairs_seen_[k] && !in_tick[k] ? 1 : 0;
  const double age_s = latest_reading_t_s_ - tick.t_s;
  h.max_tick_age_s = std::max(h.max_tick_age_s, age_s);
  PoseEstimate pose = filter_->Estimate();
  if (age_s > SensorHealth::kLateTick_s) {
    ++h.camera_ticks_late;
    // The frames show the world from where the vehicle was at capture: the
    // estimate nearest that time (control ticks), if it is still kept.
    double best = std::numeric_limits<double>::infinity();
    for (const PoseEstimate& p : pose_history_) {
      if (std::abs(p.t_s - tick.t_s) < best) {
        best = std::abs(p.t_s - tick.t_s);
        pose = p;
      }
    }
  }
  OnStereoFrames(tick.frames, pose);
}

SensorHealth OnboardStack::sensor_health() const {
  SensorHealth h = camera_health_;
  h.pose = filter_->health();
  if (navigator_) {
    h.bumper_stuck_detections = navigator_->reflexes().bumper_stuck_detections();
    h.bumper_ignored_s = navigator_->reflexes().bumper_ignored_s();
  }
  return h;
}

void OnboardStack::OnStereoFrames(std::span<const StereoFrame> frames, const PoseEstimate& pose) {
  if (mode_.oracle) return;  // the oracle plans on the true map alone
  // Each pair has its own matcher, so the pairs are matched side by side.
  for (std::size_t a = 0; a < frames.size(); ++a)
    for (std::size_t b = a + 1; b < frames.size(); ++b)
      if (frames[a].pair_index == frames[b].pair_index)
        throw std::invalid_argument(fmt::format("OnStereoFrames: two frames of stereo pair {}", frames[a].pair_index));
  for (const StereoFrame& f : frames) {
    if (f.pair_index < 0) throw std::invalid_argument(fmt::format("OnStereoFrames: stereo pair {}", f.pair_index));
    const auto k = static_cast<std::size_t>(f.pair_index);
    if (stereo_.size() <= k) stereo_.resize(k + 1);
    if (!stereo_[k]) stereo_[k] = std::make_unique<perception::StereoRange>(config_.stereo);
  }
  ranges_.assign(frames.size(), {});
  ForEachIndexConcurrently(frames.size(), [&](std::size_t k) {
    const StereoFrame& f = frames[k];
    ranges_[k] = stereo_enabled_ ? stereo_.at(static_cast<std::size_t>(f.pair_index))->ComputeRange(f, pose.X_WV)
                                 : EmptyRange(f, pose.X_WV);
  });
  ++frames_processed_;
  const double t_s = frames.empty() ? pose.t_s : frames.front().t_s;
  const LearningComponents& c = mode_.components;
  const std::size_t first = pending_.size();
  if (!c.appearance) {  // near range: the baseline's per-frame stereo votes
    std::vector<const perception::RangeImage*> views;
    for (const auto& r : ranges_) views.push_back(&r);
    pending_.push_back(geometry_mapper_->ProcessFrame(t_s, views));
  }
  if (c.learner_runs()) {
    std::vector<perception::CameraView> views;
    for (std::size_t k = 0; k < frames.size(); ++k) {
      views.push_back({&frames[k].left, &ranges_[k], frames[k].model.intrinsics});
    }
    // A bumper the reflexes took for stuck tells the learner nothing.
    BumperState bumper = bumper_;
    if (navigator_ && navigator_->reflexes().bumper_stuck()) bumper.pressed = false;
    perception::VehicleState state{pose, bumper, motor_, std::move(felt_hits_W_m_), c.experience};
    felt_hits_W_m_.clear();
    TraversabilityEvidence evidence = learner_->ProcessFrame(state, views);
    for (const auto& wc : learner_->last_classifications()) {
      for (const auto& w : wc.windows) digest_.AddValue(w.cls);
    }
    // Only the components in force speak: the cells near range (appearance),
    // the windows beyond it (far). The learner itself learns the same either way.
    if (!c.appearance || !c.far) {
      std::erase_if(evidence.cells, [&](const CellEvidence& e) {
        return (e.source == EvidenceSource::kLearnedFar) ? !c.far : !c.appearance;
      });
    }
    pending_.push_back(std::move(evidence));
  }
  for (std::size_t k = first; k < pending_.size(); ++k) {
    for (const CellEvidence& e : pending_[k].cells) {
      digest_.AddValue(e.position_W_m.x());
      digest_.AddValue(e.position_W_m.y());
      digest_.AddValue(e.obstacle_probability);
      digest_.AddValue(e.source);
      digest_.AddValue(e.felt);
    }
  }
}

planner::NavigatorOutput OnboardStack::StepNavigator(double t_s) {
  planner::NavigatorInput in;
  in.pose = filter_->Estimate();
  in.pose.t_s = t_s;
  pose_history_.push_back(in.pose);
  while (pose_history_.size() > 100) pose_history_.pop_front();  // 5 s at the default control rate
  in.bumper = bumper_;
  in.ir = ir_;
  in.motor = motor_;
  in.evidence = std::move(pending_);
  pending_.clear();
  planner::NavigatorOutput out = navigator_->Step(in);
  // Stalls and stuck pushes reach the learner at its next frame, like a
  // bumper press (which it sees itself, in the bumper state); for a stuck
  // event the navigator names only the IR returns that held the vehicle.
  const bool learner_feels = mode_.components.learner_runs() && mode_.components.experience;
  if (learner_feels && out.reflex_event != planner::ReflexEvent::kBumper)
    for (const CellEvidence& c : out.learner_feedback) felt_hits_W_m_.push_back(c.position_W_m);
  digest_.AddValue(out.command.left_mps);
  digest_.AddValue(out.command.right_mps);
  return out;
}

void OnboardStack::EndRun() {
  if (navigator_) driven_paths_.push_back(navigator_->driven_path());
}

planner::CourseMemory OnboardStack::SaveMemory() const {
  planner::CourseMemory m;
  m.world_model.emplace(*world_model_);
  m.driven_paths = driven_paths_;
  if (mode_.components.learner_runs()) {
    const std::vector<uint8_t> learner = learner_->SaveState();
    m.sections[kLearnerSection] = std::string(learner.begin(), learner.end());
  }
  return m;
}

void OnboardStack::LoadMemory(const planner::CourseMemory& memory) {
  if (memory.world_model) {
    if (!(memory.world_model->geometry() == map_geometry_)) {
      throw std::invalid_argument("the memory's world model covers another area than this course");
    }
    world_model_ = std::make_unique<planner::WorldModel>(*memory.world_model);
  }
  driven_paths_ = memory.driven_paths;
  if (auto it = memory.sections.find(kLearnerSection); it != memory.sections.end()) {
    const auto* p = reinterpret_cast<const uint8_t*>(it->second.data());
    learner_->LoadState({p, it->second.size()});
  }
}

void OnboardStack::LoadModels(const planner::CourseMemory& memory, const std::string& source_name) {
  if (!mode_.components.learner_runs())
    throw ConfigError(fmt::format("{}: mode {} runs no learner to take its models", source_name, mode_.name));
  const auto it = memory.sections.find(kLearnerSection);
  if (it == memory.sections.end())
    throw ConfigError(fmt::format("{}: holds no learner models (no section {}; a run without the learner saved it)",
                                  source_name, kLearnerSection));
  const auto* p = reinterpret_cast<const uint8_t*>(it->second.data());
  try {
    learner_->LoadModels({p, it->second.size()});
  } catch (const ConfigError& e) {
    throw ConfigError(fmt::format("{}: {}", source_name, e.what()));
  }
}

}  // namespace lagr::onboard
