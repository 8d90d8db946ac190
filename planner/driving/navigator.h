// Navigator: the onboard driving loop of one run, on the simulation clock.
// Pure: it takes the robot-interface readings (PoseEstimate, BumperState,
// IrRanges, MotorState) and the learner's TraversabilityEvidence, and returns
// WheelCommands; it never sees the simulator. Each Step:
//   1. ends the run at the goal, at time_limit_s, or tipped: the INS tilt
//      (in the pose estimate) past tip_angle_deg for tip_time_s, when the
//      vehicle lies on its side or roof and cannot go on. At the goal means within
//      ArrivalRadiusM of it by the pose estimate: the goal tolerance less a
//      margin for the estimate's error (arrival_margin_m for the GPS bias it
//      cannot see, arrival_sigmas times its own position sigma), so that the
//      robot stops only where the referee, judging the truth against the
//      whole tolerance, agrees it arrived;
//   2. fuses the evidence, the footprint (driven over) and the IR rays into
//      the world model (owned by the caller, so it outlives the run);
//   3. runs the reflexes; a hit is marked in the world model and returned in
//      `learner_feedback` for the learner (Shneier et al. §3.1 step 4): the
//      hit cells of a bumper press or stall, and for a stuck event the points
//      where the IR holding the vehicle returned (none if no IR held it);
//   4. rebuilds the cost map on the replanner's cycle when the world model
//      changed, and lets the replanner validate / replan (forced after a backup);
//   5. drives: the reflex's command while it acts, otherwise pure pursuit on
//      the current path, or stops when there is no valid path.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "planner/planning/cost_map.h"
#include "planner/planning/path.h"
#include "planner/driving/path_follower.h"
#include "planner/planner_options.h"
#include "planner/driving/reflexes.h"
#include "planner/planning/replanner.h"
#include "planner/world_model/world_model.h"
#include "vehicle/interface/command_msgs.h"
#include "vehicle/interface/onboard_msgs.h"
#include "vehicle/interface/sensor_msgs.h"

namespace lagr::planner {

struct NavigatorInput {
  PoseEstimate pose;
  BumperState bumper;
  IrRanges ir;
  MotorState motor;
  std::vector<TraversabilityEvidence> evidence;  // since the previous step
};

enum class NavigatorStatus { kDriving, kBackingUp, kNoPath, kReachedGoal, kTimedOut, kTipped };
const char* ToString(NavigatorStatus status);

struct NavigatorOutput {
  WheelCommand command;
  NavigatorStatus status = NavigatorStatus::kDriving;
  ReflexEvent reflex_event = ReflexEvent::kNone;
  std::vector<CellEvidence> learner_feedback;  // bumper/stall cells to tell the learner
  ReplanStatus replan;
  // What the reflexes saw and allowed this step, for traces: the nearer IR
  // range that returned (none when neither did) and the speed cap the IR's
  // slowing set (the follower's top speed when nothing slows it; 0 when the
  // run has ended).
  std::optional<double> ir_range_m;
  double speed_limit_mps = 0.0;
};

class Navigator {
 public:
  // `robot`: the robot as the onboard software knows it (its footprint, track,
  // top speed, bumper). `world_model` is borrowed and must outlive the
  // navigator. `seed` (the world's) replaces options.ompl.seed. The run's clock
  // starts at start_t_s.
  Navigator(const PlannerOptions& options, const RobotDescription& robot, WorldModel* world_model,
            const Eigen::Vector2d& goal_W_m, uint64_t seed, double start_t_s);

  NavigatorOutput Step(const NavigatorInput& input);
  // How close to the goal `pose` must be for the robot to declare arrival
  // (may be <= 0: then it does not, however close).
  double ArrivalRadiusM(const PoseEstimate& pose) const;

  NavigatorStatus status() const { return status_; }
  // The run is over: at the goal, timed out or tipped.
  static bool Ended(NavigatorStatus status);
  const PlannerOptions& options() const { return options_; }
  const Path& planned_path() const { return replanner_.path(); }
  const Path& driven_path() const { return driven_; }
  // The latest cost map (null before the first step).
  const CostMap* cost_map() const { return cost_map_.get(); }
  const Replanner& replanner() const { return replanner_; }
  const Reflexes& reflexes() const { return reflexes_; }
  int hit_count() const { return hit_count_; }
  // The learner's latest estimate that a sensed-only obstacle is passable (1/2
  // until the learner sends one; see sensed_passable_p_).
  double sensed_passable_p() const { return sensed_passable_p_; }

 private:
  static PlannerOptions WithSeed(PlannerOptions options, uint64_t seed);

  const PlannerOptions options_;
  const RobotDescription robot_;
  WorldModel* world_model_;  // not owned
  const Eigen::Vector2d goal_W_m_;
  const double start_t_s_;
  Replanner replanner_;
  PathFollower follower_;
  Reflexes reflexes_;
  const IrMount ir_mounts_[2];  // left, right
  std::unique_ptr<CostMap> cost_map_;
  uint64_t cost_map_revision_ = 0;
  // The learner's latest estimate that a sensed-only obstacle is passable
  // (TraversabilityEvidence), and the one the cost map was built with: the
  // probe costs (cost_map.probe_cost per metre, probe_crossing_cost_m per
  // crossing) are scaled by (1 - p) / p, the odds against a probe paying off
  // (1 at p = 1/2, before any probe).
  double sensed_passable_p_ = 0.5;
  double cost_map_passable_p_ = -1.0;
  double next_cost_map_t_s_ = -1e300;
  Path driven_;
  DriveIntent intent_ = DriveIntent::kNone;  // what the last command asked of the vehicle
  bool force_replan_ = false;
  int hit_count_ = 0;
  std::optional<double> tilted_since_t_s_;  // INS tilt past tip_angle_deg since then
  NavigatorStatus status_ = NavigatorStatus::kDriving;
};

}  // namespace lagr::planner
