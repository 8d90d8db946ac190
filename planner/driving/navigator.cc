#include "planner/driving/navigator.h"

#include <algorithm>
#include <cmath>

namespace lagr::planner {

const char* ToString(NavigatorStatus s) {
  switch (s) {
    case NavigatorStatus::kDriving: return "driving";
    case NavigatorStatus::kBackingUp: return "backing_up";
    case NavigatorStatus::kNoPath: return "no_path";
    case NavigatorStatus::kReachedGoal: return "reached_goal";
    case NavigatorStatus::kTimedOut: return "timed_out";
    case NavigatorStatus::kTipped: return "tipped";
  }
  return "?";
}

bool Navigator::Ended(NavigatorStatus s) {
  return s == NavigatorStatus::kReachedGoal || s == NavigatorStatus::kTimedOut || s == NavigatorStatus::kTipped;
}

PlannerOptions Navigator::WithSeed(PlannerOptions options, uint64_t seed) {
  options.ompl.seed = static_cast<int>(seed % 2000000000ull);
  options.Validate();
  return options;
}

Navigator::Navigator(const PlannerOptions& options, const RobotDescription& robot, WorldModel* world_model,
                     const Eigen::Vector2d& goal_W_m, uint64_t seed, double start_t_s)
    : options_(WithSeed(options, seed)),
      robot_(robot),
      world_model_(world_model),
      goal_W_m_(goal_W_m),
      start_t_s_(start_t_s),
      replanner_(options_.replanner, options_.ompl),
      follower_(options_.follower, robot_),
      reflexes_(options_.reflexes, robot_, follower_.max_speed_mps()),
      ir_mounts_{robot_.Ir(1.0), robot_.Ir(-1.0)} {
  if (world_model_ == nullptr) throw std::invalid_argument("Navigator: null world model");
}

double Navigator::ArrivalRadiusM(const PoseEstimate& pose) const {
  // The position sigma along the estimate's worst direction: the larger
  // eigenvalue of the east/north covariance.
  const Eigen::Matrix2d P = pose.covariance_xy_yaw.topLeftCorner<2, 2>();
  const double mid = 0.5 * (P(0, 0) + P(1, 1));
  const double half = 0.5 * (P(0, 0) - P(1, 1));
  const double sigma_m = std::sqrt(std::max(0.0, mid + std::hypot(half, 0.5 * (P(0, 1) + P(1, 0)))));
  const NavigatorOptions& n = options_.navigator;
  return n.goal_tolerance_m - n.arrival_margin_m - n.arrival_sigmas * sigma_m;
}

NavigatorOutput Navigator::Step(const NavigatorInput& in) {
  NavigatorOutput out;
  const double t = in.pose.t_s;
  out.command.t_s = t;
  const Eigen::Vector2d p = in.pose.X_WV.translation().head<2>();
  const double yaw = in.pose.yaw_rad;
  if (Ended(status_)) {
    out.status = status_;
    return out;
  }
  // The body's up axis against the vertical, from the INS roll and pitch.
  const double tilt_rad = std::acos(std::clamp(in.pose.X_WV.linear()(2, 2), -1.0, 1.0));
  if (tilt_rad * 180.0 / M_PI <= options_.navigator.tip_angle_deg) {
    tilted_since_t_s_.reset();
  } else if (!tilted_since_t_s_) {
    tilted_since_t_s_ = t;
  }
  if (tilted_since_t_s_ && t - *tilted_since_t_s_ >= options_.navigator.tip_time_s) {
    status_ = out.status = NavigatorStatus::kTipped;
    return out;
  }
  if ((p - goal_W_m_).norm() <= ArrivalRadiusM(in.pose)) {
    status_ = out.status = NavigatorStatus::kReachedGoal;
    return out;
  }
  if (t - start_t_s_ >= options_.navigator.time_limit_s) {
    status_ = out.status = NavigatorStatus::kTimedOut;
    return out;
  }

  // 2. Evidence into the world model.
  for (const auto& e : in.evidence) {
    world_model_->AddEvidence(e, p);
    if (e.sensed_obstacle_passable_probability >= 0.0)
      sensed_passable_p_ = std::clamp(e.sensed_obstacle_passable_probability, 1e-3, 1.0 - 1e-3);
  }
  if (driven_.points_W_m.empty() ||
      (p - driven_.points_W_m.back()).norm() >= options_.navigator.driven_mark_every_m) {
    driven_.points_W_m.push_back(p);
    world_model_->MarkDrivenOver(p, yaw, robot_.body.length_m, robot_.body.width_m);
  }
  // The two IR rangers (side +1 left, -1 right), from their mounts on the
  // robot, each looking its own way (turned outward).
  const Eigen::Vector2d fwd(std::cos(yaw), std::sin(yaw)), left(-fwd.y(), fwd.x());
  const auto ir_sensor_W = [&](double side) {
    const Eigen::Vector3d& m = ir_mounts_[side > 0 ? 0 : 1].position_V;
    return Eigen::Vector2d(p + m.x() * fwd + m.y() * left);
  };
  const auto ir_yaw = [&](double side) { return yaw + ir_mounts_[side > 0 ? 0 : 1].yaw_rad; };
  if (in.ir.max_range_m > 0.0) {
    world_model_->AddInfraredRay(ir_sensor_W(1.0), ir_yaw(1.0), in.ir.left_range_m, in.ir.max_range_m);
    world_model_->AddInfraredRay(ir_sensor_W(-1.0), ir_yaw(-1.0), in.ir.right_range_m, in.ir.max_range_m);
  }

  // 3. Reflexes.
  ReflexOutput reflex = reflexes_.Update(in.pose, in.bumper, in.ir, in.motor, intent_);
  out.reflex_event = reflex.event;
  out.speed_limit_mps = reflex.speed_limit_mps;
  out.ir_range_m = reflex.ir_range_m;
  if (reflex.event != ReflexEvent::kNone) {
    ++hit_count_;
    for (const CellEvidence& c : reflex.hit_cells) {
      world_model_->MarkHit(c.position_W_m, c.source);
      // Without probing every sensed obstacle is lethal already: nothing to mark.
      if (options_.cost_map.probe_cost > 0.0 && options_.navigator.felt_radius_m > 0.0)
        world_model_->MarkFeltAround(c.position_W_m, options_.navigator.felt_radius_m,
                                     options_.cost_map.lethal_probability);
    }
    if (reflex.event != ReflexEvent::kStuck) {
      out.learner_feedback = reflex.hit_cells;
    } else {
      // Stuck: what held the vehicle is known only where the IR holding it
      // returned (a solid: the IR sees through passable grass); held by
      // nothing the IR sees (drag), the learner is told nothing.
      for (const auto& [side, range_m] : {std::pair{1.0, in.ir.left_range_m}, std::pair{-1.0, in.ir.right_range_m}}) {
        if (!(in.ir.max_range_m > 0.0) || !(range_m < options_.reflexes.ir_slow_m)) continue;
        const Eigen::Vector2d ray(std::cos(ir_yaw(side)), std::sin(ir_yaw(side)));
        out.learner_feedback.push_back({ir_sensor_W(side) + range_m * ray, 1.0f, EvidenceSource::kStall});
      }
    }
  }
  if (reflex.backup_finished) force_replan_ = true;

  // 4. Cost map and replanning.
  const bool map_due = t >= next_cost_map_t_s_ || force_replan_;
  if (!cost_map_ || (map_due && (world_model_->revision() != cost_map_revision_ ||
                                  sensed_passable_p_ != cost_map_passable_p_))) {
    cost_map_ = std::make_unique<CostMap>(
        CostMap::FromWorldModel(*world_model_, options_.cost_map.AtPassableProbability(sensed_passable_p_)));
    cost_map_revision_ = world_model_->revision();
    cost_map_passable_p_ = sensed_passable_p_;
    next_cost_map_t_s_ = t + options_.replanner.cycle_period_s;
  }
  if (!reflex.backing_up) {
    out.replan = replanner_.Update(t, *cost_map_, p, goal_W_m_, force_replan_);
    force_replan_ = false;
  }

  // 5. Drive.
  if (reflex.override_command) {
    out.command = *reflex.override_command;
    out.status = NavigatorStatus::kBackingUp;
    intent_ = DriveIntent::kNone;
  } else if (!replanner_.has_path()) {
    out.status = NavigatorStatus::kNoPath;
    intent_ = DriveIntent::kNone;
  } else {
    const FollowerOutput f = follower_.Update(in.pose, replanner_.path(), cost_map_.get(), reflex.speed_limit_mps);
    out.command = f.command;
    out.status = NavigatorStatus::kDriving;
    intent_ = f.turning_in_place ? DriveIntent::kTurnInPlace : DriveIntent::kForward;
  }
  status_ = out.status;
  return out;
}

}  // namespace lagr::planner
