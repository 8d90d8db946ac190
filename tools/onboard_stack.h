// OnboardStack: the robot's own software for a course, fed only through the
// robot interface (vehicle/interface): the pose filter, stereo range, the
// paper's learner (or the geometry baseline), the world model and the
// navigator. The live course runner and `lagr replay` drive the same class
// with the same messages in the same order, which is what makes a replay
// reproduce a live run exactly.
//
// Message order within one physics step (the runner keeps it, the log keeps
// it): navigation readings, then the stereo frames of a camera tick, then the
// navigator step of a control tick.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "perception/perception_options.h"
#include "perception/range_image.h"
#include "perception/stereo_obstacle_mapper.h"
#include "perception/stereo_options.h"
#include "perception/stereo_range.h"
#include "perception/traversability_learner.h"
#include "planner/memory_file.h"
#include "planner/navigator.h"
#include "planner/planner_options.h"
#include "planner/world_model.h"
#include "vehicle/interface/command_msgs.h"
#include "vehicle/interface/sensor_msgs.h"
#include "vehicle/pose_filter.h"

namespace lagr::tools {

enum class OnboardMode {
  kLearn,     // the full system: the paper's learner, memory across runs
  kGeometry,  // baseline: stereo obstacle detection only, no memory between runs
  kOracle,    // the world model is given the true map (by the caller); no perception
};
const char* ToString(OnboardMode mode);
OnboardMode ParseOnboardMode(const std::string& name);  // throws std::invalid_argument

struct OnboardConfig {
  vehicle::PoseFilterOptions pose_filter;
  perception::StereoOptions stereo;
  perception::PerceptionOptions perception;
  planner::PlannerOptions planner;

  // pose_filter, perception (and its stereo keys) from the vehicle file,
  // planner from the planner file.
  static OnboardConfig Load(const std::string& vehicle_yaml, const std::string& planner_yaml);
};

// What the robot is told about the course.
struct CourseTask {
  Eigen::Isometry3d X_WV_start = Eigen::Isometry3d::Identity();
  Eigen::Vector2d goal_W_m = Eigen::Vector2d::Zero();
  double goal_tolerance_m = 1.0;
  double time_limit_s = 600.0;
  uint64_t seed = 1;
  // The course area the robot may use (LAGR teams were told the course's
  // bounds): the world model covers it, and a geofence of geofence_m inside its
  // edge is marked as obstacle so no plan leads off the terrain.
  Eigen::Vector2d area_min_W_m = Eigen::Vector2d(-50, -50);
  Eigen::Vector2d area_max_W_m = Eigen::Vector2d(50, 50);
  double geofence_m = 1.0;
};

class OnboardStack {
 public:
  OnboardStack(const OnboardConfig& config, const CourseTask& task, OnboardMode mode);

  // Starts run `run` (1-based) at simulation time t_s from the course start:
  // a fresh pose filter and navigator; the world model and the learner keep
  // what they learned, except in geometry mode, which forgets between runs.
  void BeginRun(int run, double t_s, bool stereo_enabled);

  void OnGps(const GpsFix& fix);
  void OnImu(const ImuSample& imu);
  void OnEncoders(const WheelEncoders& encoders);
  void OnIr(const IrRanges& ir) { ir_ = ir; }
  void OnBumper(const BumperState& bumper) { bumper_ = bumper; }
  void OnMotor(const MotorState& motor) { motor_ = motor; }
  // All stereo pairs of one camera tick: range, perception, evidence.
  void OnStereoFrames(std::span<const StereoFrame> frames);
  // One control tick: the navigator consumes the evidence gathered since the last.
  planner::NavigatorOutput StepNavigator(double t_s);

  PoseEstimate pose_estimate() const { return filter_->Estimate(); }
  OnboardMode mode() const { return mode_; }
  planner::WorldModel& world_model() { return *world_model_; }
  const planner::WorldModel& world_model() const { return *world_model_; }
  const perception::TraversabilityLearner& learner() const { return *learner_; }
  const planner::Navigator* navigator() const { return navigator_.get(); }
  // Last camera tick's range images and, in learn mode, classifications.
  const std::vector<perception::RangeImage>& last_ranges() const { return ranges_; }
  const std::vector<planner::Path>& driven_paths() const { return driven_paths_; }
  int frames_processed() const { return frames_processed_; }
  // FNV-1a digest of everything the stack produced so far: each frame's
  // evidence cells and window classes, each navigator command. Equal digests
  // mean a replay reproduced the live run's learner output exactly.
  uint64_t output_digest() const { return digest_; }

  // The memory of the course (world model, driven paths, learner state).
  planner::CourseMemory SaveMemory() const;
  void LoadMemory(const planner::CourseMemory& memory);
  // Closes the current run's driven path into driven_paths().
  void EndRun();

 private:
  void MarkGeofence();  // see CourseTask::geofence_m

  const OnboardConfig config_;
  const CourseTask task_;
  const OnboardMode mode_;
  const planner::GridGeometry map_geometry_;
  std::unique_ptr<vehicle::PoseFilter> filter_;
  std::array<std::unique_ptr<perception::StereoRange>, 2> stereo_;
  std::unique_ptr<perception::TraversabilityLearner> learner_;
  std::unique_ptr<perception::StereoObstacleMapper> geometry_mapper_;
  std::unique_ptr<planner::WorldModel> world_model_;
  std::unique_ptr<planner::Navigator> navigator_;
  std::vector<planner::Path> driven_paths_;
  std::vector<TraversabilityEvidence> pending_;
  std::vector<Eigen::Vector2d> felt_hits_W_m_;  // stall and stuck points for the learner's next frame
  std::vector<perception::RangeImage> ranges_;
  bool stereo_enabled_ = true;
  int run_ = 0;
  int frames_processed_ = 0;
  uint64_t digest_ = 0xcbf29ce484222325ULL;
  void Digest(const void* data, std::size_t size);
  template <typename T>
  void Digest(const T& value) { Digest(&value, sizeof(T)); }
  IrRanges ir_;
  BumperState bumper_;
  MotorState motor_;
};

}  // namespace lagr::tools
