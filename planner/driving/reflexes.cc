#include "planner/driving/reflexes.h"

#include <algorithm>
#include <cmath>

namespace lagr::planner {

Reflexes::Reflexes(const ReflexOptions& options, const RobotDescription& robot, double max_speed_mps)
    : options_(options), hit_ahead_m_(robot.body.front_x_m() + options.hit_beyond_bumper_m), max_speed_mps_(max_speed_mps) {
  options_.Validate();
  robot.Validate();
  options_.CheckFor(robot);
}

void Reflexes::StartBackup(const PoseEstimate& pose, ReflexEvent event, ReflexOutput& out) {
  backing_up_ = true;
  backup_start_W_m_ = pose.X_WV.translation().head<2>();
  backup_start_t_s_ = pose.t_s;
  anchor_W_m_.reset();
  turn_anchor_.reset();
  backup_event_ = event;
  released_in_backup_ = false;
  out.event = event;
  const Eigen::Vector2d fwd(std::cos(pose.yaw_rad), std::sin(pose.yaw_rad)), left(-fwd.y(), fwd.x());
  const Eigen::Vector2d hit = backup_start_W_m_ + hit_ahead_m_ * fwd;
  const EvidenceSource source = event == ReflexEvent::kBumper ? EvidenceSource::kBumper : EvidenceSource::kStall;
  // Cells across the bumper, every 0.1 m (half a default cell).
  const int n = static_cast<int>(std::floor(options_.hit_half_width_m / 0.1 + 1e-9));
  for (int k = -n; k <= n; ++k) out.hit_cells.push_back({hit + (0.1 * k) * left, 1.0f, source});
  // Stop now; the backup starts on the next step.
  out.backing_up = true;
  out.override_command = WheelCommand{pose.t_s, 0.0, 0.0};
}

ReflexOutput Reflexes::Update(const PoseEstimate& pose, const BumperState& bumper, const IrRanges& ir,
                              const MotorState& motor, DriveIntent intent) {
  const bool driving_forward = intent == DriveIntent::kForward;
  ReflexOutput out;
  out.speed_limit_mps = max_speed_mps_;
  if (ir.max_range_m > 0.0) {
    for (const double range_m : {ir.left_range_m, ir.right_range_m})
      if (range_m < ir.max_range_m) out.ir_range_m = std::min(out.ir_range_m.value_or(range_m), range_m);
  }
  const Eigen::Vector2d p = pose.X_WV.translation().head<2>();
  const double dt_s = last_t_s_ ? std::max(0.0, pose.t_s - *last_t_s_) : 0.0;
  last_t_s_ = pose.t_s;
  if (bumper_stuck_) {
    if (bumper.pressed) {
      bumper_ignored_s_ += dt_s;
    } else {
      bumper_stuck_ = false;  // it works again
    }
  }
  if (backing_up_) {
    if (!bumper.pressed) released_in_backup_ = true;
    const bool done = (p - backup_start_W_m_).norm() >= options_.backup_distance_m ||
                      pose.t_s - backup_start_t_s_ >= options_.backup_timeout_s;
    if (!done) {
      out.backing_up = true;
      out.override_command = WheelCommand{pose.t_s, -options_.backup_speed_mps, -options_.backup_speed_mps};
      return out;
    }
    backing_up_ = false;
    out.backup_finished = true;
    anchor_W_m_.reset();
    if (backup_event_ == ReflexEvent::kBumper && bumper.pressed && !released_in_backup_) {
      bumper_stuck_ = true;
      ++bumper_stuck_detections_;
    }
  }
  if (bumper.pressed && !bumper_stuck_) {
    StartBackup(pose, ReflexEvent::kBumper, out);
    return out;
  }
  const bool straining = driving_forward &&
                         std::max(motor.left_current_a, motor.right_current_a) >= options_.stall_current_a &&
                         std::abs(pose.speed_mps) < options_.stall_speed_mps;
  if (!straining) {
    stall_since_t_s_.reset();
  } else if (!stall_since_t_s_) {
    stall_since_t_s_ = pose.t_s;
  } else if (pose.t_s - *stall_since_t_s_ >= options_.stall_time_s) {
    stall_since_t_s_.reset();
    StartBackup(pose, ReflexEvent::kStall, out);
    return out;
  }
  // IR: the nearer of the two ranges, when it saw something.
  const double ir_m = out.ir_range_m.value_or(std::numeric_limits<double>::infinity());
  if (ir_m < options_.ir_slow_m) {
    const double f = options_.ir_slow_m > options_.ir_stop_m
                         ? std::clamp((ir_m - options_.ir_stop_m) / (options_.ir_slow_m - options_.ir_stop_m), 0.0, 1.0)
                         : 0.0;
    out.speed_limit_mps = max_speed_mps_ * f;
  }
  // Stuck: no progress from the anchor for stuck_time_s while meant to drive.
  if (!driving_forward) {
    anchor_W_m_.reset();
  } else if (!anchor_W_m_ || (p - *anchor_W_m_).norm() >= options_.stuck_progress_m) {
    anchor_W_m_ = p;
    anchor_t_s_ = pose.t_s;
  } else if (pose.t_s - anchor_t_s_ >= options_.stuck_time_s) {
    StartBackup(pose, ReflexEvent::kStuck, out);
    return out;
  }
  // Stuck turning in place: neither turned nor moved for stuck_time_s.
  if (intent != DriveIntent::kTurnInPlace) {
    turn_anchor_.reset();
  } else if (!turn_anchor_ || (p - turn_anchor_->head<2>()).norm() >= options_.stuck_progress_m ||
             std::abs(std::remainder(pose.yaw_rad - turn_anchor_->z(), 2.0 * M_PI)) >= options_.stuck_turn_rad) {
    turn_anchor_ = Eigen::Vector3d(p.x(), p.y(), pose.yaw_rad);
    turn_anchor_t_s_ = pose.t_s;
  } else if (pose.t_s - turn_anchor_t_s_ >= options_.stuck_time_s) {
    StartBackup(pose, ReflexEvent::kStuck, out);
    out.hit_cells.clear();
  }
  return out;
}

}  // namespace lagr::planner
