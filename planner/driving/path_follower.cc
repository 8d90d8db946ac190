#include "planner/driving/path_follower.h"

#include <algorithm>
#include <cmath>

namespace lagr::planner {
namespace {

// A move made to gain room for a turn: its speed, as a fraction of the top
// speed, and the radius of its arc (the inner wheels at 30 % of the outer).
constexpr double kClearingSpeedFraction = 0.25;
constexpr double kClearingTurnRadiusM = 0.5;

}  // namespace

PathFollower::PathFollower(const PathFollowerOptions& options, const RobotDescription& robot)
    : options_(options),
      max_speed_mps_(options.max_speed_mps.value_or(robot.drive.max_speed_mps)),
      track_width_m_(robot.drive.track_width_m) {
  options_.Validate();
  robot.Validate();
  options_.CheckFor(robot);
}

WheelCommand PathFollower::ToWheels(double t_s, double v, double w) const {
  WheelCommand c;
  c.t_s = t_s;
  c.left_mps = v - 0.5 * w * track_width_m_;
  c.right_mps = v + 0.5 * w * track_width_m_;
  const double m = std::max(std::abs(c.left_mps), std::abs(c.right_mps));
  if (m > max_speed_mps_) {
    c.left_mps *= max_speed_mps_ / m;
    c.right_mps *= max_speed_mps_ / m;
  }
  return c;
}

FollowerOutput PathFollower::Update(const PoseEstimate& pose, const Path& path, const CostMap* map,
                                    double speed_limit_mps) {
  FollowerOutput out;
  out.command.t_s = pose.t_s;
  if (path.empty()) return out;
  const Eigen::Vector2d p = pose.X_WV.translation().head<2>();
  const double s = path.ClosestArcLength(p);
  const double length = path.Length();
  out.remaining_m = std::max(0.0, length - s);
  // The lookahead shrinks (to a fifth at most) while the chord to its point
  // would cross a lethal cell: where the path bends round a corner the arc
  // then follows the bend instead of cutting it, and the 1.2 m body no longer
  // swings into the wall it was planned to pass. Skipped when the vehicle
  // itself stands in a lethal (inflated) cell, where every chord is blocked.
  double lookahead_m = options_.lookahead_m;
  if (map != nullptr && !map->IsLethalAt(p)) {
    while (lookahead_m > 0.2 * options_.lookahead_m &&
           !map->SegmentIsFree(p, path.PointAt(std::min(length, s + lookahead_m))))
      lookahead_m -= 0.1 * options_.lookahead_m;
  }
  const Eigen::Vector2d target = path.PointAt(std::min(length, s + lookahead_m));
  const Eigen::Vector2d d = target - p;
  const double dist = d.norm();
  if (dist < 1e-6) return out;
  const double alpha = std::remainder(std::atan2(d.y(), d.x()) - pose.yaw_rad, 2.0 * M_PI);
  out.heading_error_rad = alpha;
  if (std::abs(alpha) > options_.turn_in_place_rad) turning_ = true;
  if (turning_ && std::abs(alpha) < 0.5 * options_.turn_in_place_rad) turning_ = false;
  if (turning_ && map != nullptr && options_.turn_clearance_m > 0.0) {
    // The corners swing out to the circumscribed radius: on a ditch's lip or
    // beside a wall the turn would put them over the drop or into the wall.
    // Make the one-cell move, forward or back, straight or on a tight arc
    // that already turns the right way, that gains the most clearance.
    const double clearance_m = options_.turn_clearance_m;
    const double here_m = map->ObstacleDistanceWithin(p, clearance_m);
    if (here_m < clearance_m) {
      const double step_m = map->geometry().resolution_m;
      const double v_forward = std::min(kClearingSpeedFraction * max_speed_mps_, speed_limit_mps);
      const double v_back = -kClearingSpeedFraction * max_speed_mps_;
      const double turn_sign = alpha >= 0.0 ? 1.0 : -1.0;
      double best_m = here_m + 1e-6, best_v = 0.0, best_w = 0.0;
      for (const double v : {v_forward, v_back}) {
        if (v == 0.0) continue;
        for (const double curvature : {0.0, turn_sign / kClearingTurnRadiusM}) {
          // Straight first, so that an arc wins only by gaining more.
          const double ds = std::copysign(step_m, v), dtheta = step_m * curvature;
          const double mid_yaw = pose.yaw_rad + 0.5 * dtheta;
          const Eigen::Vector2d q = p + ds * Eigen::Vector2d(std::cos(mid_yaw), std::sin(mid_yaw));
          const double gained_m = map->ObstacleDistanceWithin(q, clearance_m);
          if (gained_m > best_m) {
            best_m = gained_m;
            best_v = v;
            best_w = std::abs(v) * curvature;
          }
        }
      }
      if (best_v != 0.0) {
        out.clearing_for_turn = true;
        out.speed_mps = best_v;
        out.yaw_rate_radps = best_w;
        out.command = ToWheels(pose.t_s, best_v, best_w);
        return out;
      }
    }
  }
  if (turning_) {
    out.turning_in_place = true;
    // Slow the turn as the error closes, so it does not overshoot.
    const double w = std::copysign(std::min(options_.turn_in_place_rate_radps, 2.0 * std::abs(alpha)), alpha);
    out.yaw_rate_radps = w;
    out.command = ToWheels(pose.t_s, 0.0, w);
    return out;
  }
  double v = std::min(max_speed_mps_, speed_limit_mps);
  if (map != nullptr && options_.slow_window_m > 0.0) {
    double worst = 0.0;
    for (double a = s; a <= std::min(length, s + options_.slow_window_m); a += 0.5 * map->geometry().resolution_m) {
      const double c = map->CostAt(path.PointAt(a));
      if (std::isfinite(c)) worst = std::max(worst, c);
    }
    v /= 1.0 + worst / options_.slow_cost;
  }
  if (options_.goal_slow_distance_m > 0.0)
    v = std::min(v, std::max(options_.min_speed_mps,
                             max_speed_mps_ * out.remaining_m / options_.goal_slow_distance_m));
  v = std::max(0.0, std::min(v, speed_limit_mps));
  const double curvature = 2.0 * std::sin(alpha) / dist;
  if (std::abs(curvature) * v > options_.max_yaw_rate_radps) v = options_.max_yaw_rate_radps / std::abs(curvature);
  out.speed_mps = v;
  out.yaw_rate_radps = v * curvature;
  out.command = ToWheels(pose.t_s, v, out.yaw_rate_radps);
  return out;
}

}  // namespace lagr::planner
