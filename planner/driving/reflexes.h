// Reflexes: what the vehicle does before any plan can react.
//   - Bumper pressed (or a stall: motor current at stall_current_a, or no
//     progress of stuck_progress_m for stuck_time_s while the follower drives
//     forward): stop, back up backup_distance_m straight at backup_speed_mps
//     (or until backup_timeout_s), and report the hit. The hit marks the cells
//     across the bumper, hit_beyond_bumper_m beyond the robot's bumper face, as not
//     traversable: the navigator puts them in the world model and hands them
//     to the learner, which lowers the traversability of that cell and its
//     model (Shneier et al. §3.1 step 4). When the backup ends the navigator
//     replans.
//   - IR: the nearer forward IR range under ir_slow_m scales the forward speed
//     limit down linearly, to zero at ir_stop_m (turning in place stays
//     allowed). A vehicle held there by the IR counts as stuck after
//     stuck_time_s and backs up like after a hit.
//   - Stuck turning in place: the follower turns on the spot, and for
//     stuck_time_s the pose estimate neither turned stuck_turn_rad nor moved
//     stuck_progress_m, whatever the wheels do (wedged against a wall or a
//     step, high-centred, its wheels in the air after a fall): a stuck event,
//     and the same backup, with no cells marked (nothing says where the
//     obstacle is).
//   - A stuck bumper: a press that held through a whole backup, never
//     released while the vehicle backed away from what it touched, is taken
//     for a stuck switch; the bumper is ignored until it reads released (the IR,
//     stall and stuck reflexes still guard the vehicle), so a stuck bumper
//     does not hold the vehicle backing up for ever.
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "planner/planner_options.h"
#include "vehicle/interface/command_msgs.h"
#include "vehicle/interface/onboard_msgs.h"
#include "vehicle/interface/robot_description.h"
#include "vehicle/interface/sensor_msgs.h"

namespace lagr::planner {

enum class ReflexEvent { kNone, kBumper, kStall, kStuck };

// What the follower is commanding: forward progress, a turn on the spot, or
// neither (stopped, no path, at the goal).
enum class DriveIntent { kNone, kForward, kTurnInPlace };

struct ReflexOutput {
  bool backing_up = false;
  std::optional<WheelCommand> override_command;  // set while the reflex drives
  double speed_limit_mps = 0.0;                   // forward speed cap (IR), set by Update
  std::optional<double> ir_range_m;               // the nearer IR range that returned, if either did
  ReflexEvent event = ReflexEvent::kNone;         // a new hit this step
  std::vector<CellEvidence> hit_cells;            // obstacle evidence of that hit
  bool backup_finished = false;                   // the backup ended this step: replan
};

class Reflexes {
 public:
  // `robot`: its bumper face and top speed; `max_speed_mps`: the follower's top
  // speed, which the IR reflex scales down.
  Reflexes(const ReflexOptions& options, const RobotDescription& robot, double max_speed_mps);

  // `intent`: what the follower commands now. Missing progress means stuck
  // only while it drives forward (no progress of position) or turns in place
  // (neither heading nor position changes); the stall reflex only forward.
  ReflexOutput Update(const PoseEstimate& pose, const BumperState& bumper, const IrRanges& ir,
                      const MotorState& motor, DriveIntent intent);

  bool backing_up() const { return backing_up_; }
  // The bumper is taken for stuck now, and is being ignored.
  bool bumper_stuck() const { return bumper_stuck_; }
  int bumper_stuck_detections() const { return bumper_stuck_detections_; }
  double bumper_ignored_s() const { return bumper_ignored_s_; }
  const ReflexOptions& options() const { return options_; }

 private:
  void StartBackup(const PoseEstimate& pose, ReflexEvent event, ReflexOutput& out);

  const ReflexOptions options_;
  const double hit_ahead_m_;  // of the footprint centre: the bumper face + hit_beyond_bumper_m
  const double max_speed_mps_;
  bool backing_up_ = false;
  Eigen::Vector2d backup_start_W_m_ = Eigen::Vector2d::Zero();
  double backup_start_t_s_ = 0.0;
  std::optional<Eigen::Vector2d> anchor_W_m_;  // where progress was last measured from
  std::optional<double> stall_since_t_s_;      // high current at low speed since then
  double anchor_t_s_ = 0.0;
  // Turning in place: where and how the vehicle was headed when the turn was
  // last seen to progress, and since when.
  std::optional<Eigen::Vector3d> turn_anchor_;  // x, y, yaw
  double turn_anchor_t_s_ = 0.0;
  ReflexEvent backup_event_ = ReflexEvent::kNone;  // what started the current backup
  bool released_in_backup_ = false;                // the bumper read released during it
  bool bumper_stuck_ = false;
  int bumper_stuck_detections_ = 0;
  double bumper_ignored_s_ = 0.0;
  std::optional<double> last_t_s_;
};

}  // namespace lagr::planner
