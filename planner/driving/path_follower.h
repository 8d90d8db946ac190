// PathFollower: pure pursuit for the skid-steer LAGR drive.
//
// The lookahead point is lookahead_m along the path beyond the vehicle's
// projection onto it, or nearer (down to a fifth of it) where the straight
// chord to it would cross a lethal cell of the map: round a corner the
// vehicle follows the bend rather than cutting it (cf. the collision check of
// Nav2's regulated pure pursuit). With heading error alpha to that point, the arc through
// it has curvature k = 2 sin(alpha) / d. When |alpha| exceeds
// turn_in_place_rad the vehicle turns on the spot (skid steer can) until the
// error falls under half that; otherwise it drives the arc. With
// turn_clearance_m > 0 a turn waits for room: while the nearest obstacle cell
// is nearer than that and a one-cell move, forward or back, straight or on a
// 0.5 m arc turning the way the turn would, takes the centre farther from it,
// the vehicle makes the move that gains most, at a quarter of its top speed
// (the body's corners sweep its circumscribed radius in a turn). Forward speed is
// the top speed at most (max_speed_mps, or the robot's), reduced
//   - in costly cells: by 1 / (1 + c / slow_cost), c the highest cell cost
//     within slow_window_m ahead on the path (inflation costs near obstacles
//     count, so it slows near obstacles too);
//   - near the end of the path: linearly within goal_slow_distance_m;
//   - by the caller's limit (the IR reflex);
//   - so that the yaw rate stays within max_yaw_rate_radps.
// Wheel speeds: left = v - w b / 2, right = v + w b / 2 (b the robot's track
// width), scaled together when one exceeds the top speed.
#pragma once

#include "planner/planning/cost_map.h"
#include "planner/planning/path.h"
#include "planner/planner_options.h"
#include "vehicle/interface/command_msgs.h"
#include "vehicle/interface/robot_description.h"

namespace lagr::planner {

struct FollowerOutput {
  WheelCommand command;
  double heading_error_rad = 0.0;
  bool turning_in_place = false;
  bool clearing_for_turn = false;  // moving, straight or on an arc, to gain room for a turn
  double speed_mps = 0.0;     // forward speed commanded
  double yaw_rate_radps = 0.0;
  double remaining_m = 0.0;   // path length left beyond the projection
};

class PathFollower {
 public:
  // `robot`: its track width and top speed.
  PathFollower(const PathFollowerOptions& options, const RobotDescription& robot);

  // `map` may be null (no cost slowdown). `speed_limit_mps` caps forward speed.
  FollowerOutput Update(const PoseEstimate& pose, const Path& path, const CostMap* map, double speed_limit_mps);

  // Left/right wheel speeds for a forward speed and yaw rate, within the top speed.
  WheelCommand ToWheels(double t_s, double speed_mps, double yaw_rate_radps) const;
  const PathFollowerOptions& options() const { return options_; }
  double max_speed_mps() const { return max_speed_mps_; }

 private:
  const PathFollowerOptions options_;
  const double max_speed_mps_;  // options' or the robot's
  const double track_width_m_;
  bool turning_ = false;  // turn-in-place hysteresis
};

}  // namespace lagr::planner
