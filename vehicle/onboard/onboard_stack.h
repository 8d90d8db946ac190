// OnboardStack: the robot's own software for a course, wired: the pose filter,
// stereo range, the paper's learner (or the geometry baseline), the world
// model and the navigator. Which learning components are in force is its
// OnboardMode (vehicle/onboard/learning_components.h). It is fed one thing only, the robot's input stream
// (vehicle/interface/robot_stream.h), through Receive(); the live course
// runner and `lagr replay` feed it the same stream, which is what makes a
// replay reproduce a live run exactly.
#pragma once

#include <array>
#include <deque>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "perception/learner/perception_options.h"
#include "perception/stereo/range_image.h"
#include "perception/obstacles/stereo_obstacle_mapper.h"
#include "perception/stereo/stereo_options.h"
#include "perception/stereo/stereo_range.h"
#include "perception/learner/traversability_learner.h"
#include "planner/world_model/memory_file.h"
#include "planner/driving/navigator.h"
#include "planner/planner_options.h"
#include "planner/world_model/world_model.h"
#include "tools/common/hash.h"
#include "vehicle/interface/command_msgs.h"
#include "vehicle/interface/course_task.h"
#include "vehicle/interface/robot_description.h"
#include "vehicle/interface/robot_stream.h"
#include "vehicle/interface/sensor_msgs.h"
#include "vehicle/onboard/learning_components.h"
#include "vehicle/onboard/sensor_health.h"
#include "perception/pose/pose_filter.h"

namespace lagr::onboard {

struct OnboardConfig {
  // From the vehicle file: the robot the software drives, as it believes it
  // to be (the description with the file's calibration errors).
  RobotDescription robot;
  perception::PoseFilterOptions pose_filter;
  perception::StereoOptions stereo;
  perception::PerceptionOptions perception;
  planner::PlannerOptions planner;

  // robot, pose_filter, perception (and its stereo keys) from the vehicle
  // file, planner from the planner file; the planner must suit the robot.
  static OnboardConfig Load(const std::string& vehicle_yaml, const std::string& planner_yaml);
};

class OnboardStack {
 public:
  OnboardStack(const OnboardConfig& config, const CourseTask& task, const OnboardMode& mode);

  // Consumes the next message of the input stream. A ControlTick returns the
  // navigator's output (the wheel command among it); other messages return
  // nothing. RunStart begins a run with a fresh pose filter and navigator; the
  // learner keeps its models, and with the memory component the world model,
  // the driven paths and the learner's grid are kept too (without it they are
  // forgotten from run 2 on). RunEnd closes the run's driven path.
  std::optional<planner::NavigatorOutput> Receive(const RobotInput& input);

  PoseEstimate pose_estimate() const { return filter_->Estimate(); }
  const OnboardMode& mode() const { return mode_; }
  const LearningComponents& components() const { return mode_.components; }
  planner::WorldModel& world_model() { return *world_model_; }
  const planner::WorldModel& world_model() const { return *world_model_; }
  const perception::TraversabilityLearner& learner() const { return *learner_; }
  const planner::Navigator* navigator() const { return navigator_.get(); }
  // Last camera tick's range images and, in learn mode, classifications.
  const std::vector<perception::RangeImage>& last_ranges() const { return ranges_; }
  const std::vector<planner::Path>& driven_paths() const { return driven_paths_; }
  // The evidence produced since the last control tick, in order: what the
  // navigator fuses into the world model at the next one.
  const std::vector<TraversabilityEvidence>& pending_evidence() const { return pending_; }
  int frames_processed() const { return frames_processed_; }
  // What the software noticed of its sensors in the current run.
  SensorHealth sensor_health() const;
  // FNV-1a digest of everything the stack produced so far: each frame's
  // evidence cells and window classes, each navigator command. Equal digests
  // mean a replay reproduced the live run's learner output exactly.
  uint64_t output_digest() const { return digest_.value(); }

  // The memory of the course (world model, driven paths, and the learner
  // state when the learner runs).
  planner::CourseMemory SaveMemory() const;
  void LoadMemory(const planner::CourseMemory& memory);
  // Only the learner's models from a memory of any course (`lagr course
  // --models`; TraversabilityLearner::LoadModels); the world model and driven
  // paths stay empty. Throws ConfigError naming `source_name` when the memory
  // holds no learner state or a bad one, or when this mode runs no learner.
  void LoadModels(const planner::CourseMemory& memory, const std::string& source_name);
  // FNV-1a 64 of the learner's saved state: a log of a run started from
  // --models records it, so a replay can check it starts from the same models.
  uint64_t LearnerStateDigest() const { return Fnv1a64::Of(learner_->SaveState()); }
 private:
  void BeginRun(const RunStart& start);
  void EndRun();
  void OnCameraTick(const CameraTick& tick);
  void OnStereoFrames(std::span<const StereoFrame> frames, const PoseEstimate& pose);
  planner::NavigatorOutput StepNavigator(double t_s);
  void MarkGeofence();  // see CourseTask::geofence_m

  const OnboardConfig config_;
  const CourseTask task_;
  const OnboardMode mode_;
  const planner::GridGeometry map_geometry_;
  std::unique_ptr<perception::PoseFilter> filter_;
  std::vector<std::unique_ptr<perception::StereoRange>> stereo_;  // one matcher per pair, made on its first frame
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
  Fnv1a64 digest_;
  // Camera health of the run (SensorHealth) and the pose history that late ticks use.
  SensorHealth camera_health_;
  double latest_reading_t_s_ = 0.0;
  double newest_tick_t_s_ = -1.0;
  double tick_period_s_ = 0.0;     // the shortest interval seen between ticks
  std::vector<bool> pairs_seen_;
  std::deque<PoseEstimate> pose_history_;  // at control ticks, the last few seconds
  IrRanges ir_;
  BumperState bumper_;
  MotorState motor_;
};

}  // namespace lagr::onboard
