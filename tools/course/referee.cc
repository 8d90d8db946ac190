#include "tools/course/referee.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "tools/common/euler_angles.h"
#include "tools/course/course_simulation.h"

namespace lagr::tools {

Referee::Referee(const sim::TrueMap& truth, const CourseTask& task, double step_s, double path_sample_period_s)
    : truth_(truth), task_(task), step_s_(step_s), path_sample_steps_(StepsPer(path_sample_period_s, step_s)) {}

void Referee::StartRun(int run, double t0_s, const Eigen::Isometry3d& X_WV_true) {
  rr_ = RunResult{};
  rr_.run = run;
  t0_s_ = t0_s;
  step_ = 0;
  bumper_was_pressed_ = false;
  last_xy_ = X_WV_true.translation().head<2>();
  to_goal_m_ = (last_xy_ - task_.goal_W_m).norm();
  rr_.driven_path_W_m.push_back(last_xy_);
}

void Referee::OnBumper(const BumperState& bumper) {
  if (bumper.pressed && !bumper_was_pressed_) ++rr_.bumper_hits;
  bumper_was_pressed_ = bumper.pressed;
}

void Referee::OnNavigator(const planner::NavigatorOutput& out) {
  if (out.reflex_event == planner::ReflexEvent::kStuck || out.reflex_event == planner::ReflexEvent::kStall) {
    ++rr_.stalls;
  }
  if (out.status == planner::NavigatorStatus::kTipped) rr_.tip_detected = true;
}

bool Referee::OnStep(double t_s, const Eigen::Isometry3d& X_WV_true) {
  ++step_;
  const Eigen::Vector2d xy = X_WV_true.translation().head<2>();
  rr_.path_length_m += (xy - last_xy_).norm();
  last_xy_ = xy;
  if (truth_.TrueClassAt(xy.x(), xy.y()) == sim::TrueClass::kObstacle) rr_.time_in_untraversable_s += step_s_;
  const Eigen::Matrix3d& R = X_WV_true.linear();
  constexpr double kDeg = 180.0 / std::numbers::pi;
  const EulerAnglesZyx attitude = EulerAnglesZyxOf(R);
  rr_.max_roll_deg = std::max(rr_.max_roll_deg, std::abs(attitude.roll_rad) * kDeg);
  rr_.max_pitch_deg = std::max(rr_.max_pitch_deg, std::abs(attitude.pitch_rad) * kDeg);
  if (std::acos(std::clamp(R(2, 2), -1.0, 1.0)) * kDeg >= kTippedTiltDeg) rr_.tipped = true;
  if (step_ % path_sample_steps_ == 0) rr_.driven_path_W_m.push_back(xy);
  to_goal_m_ = (xy - task_.goal_W_m).norm();
  rr_.time_s = t_s - t0_s_;
  if (to_goal_m_ <= task_.goal_tolerance_m) {
    rr_.reached_goal = true;
    return true;
  }
  return false;
}

RunResult Referee::EndRun(double t_s) {
  rr_.time_s = t_s - t0_s_;
  rr_.final_to_goal_m = to_goal_m_;
  rr_.driven_path_W_m.push_back(last_xy_);
  return rr_;
}

}  // namespace lagr::tools
