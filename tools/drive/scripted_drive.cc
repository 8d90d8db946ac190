#include "tools/drive/scripted_drive.h"

#include <cmath>

namespace lagr::tools {

ScriptedDriveResult RunScriptedDrive(vehicle::SimulatedRobot& robot, const WheelCommandScript& script,
                                     const perception::PoseFilterOptions& filter_options) {
  ScriptedDriveResult r;
  perception::PoseFilter filter(filter_options);
  filter.Initialize(robot.time_s(), robot.true_pose());
  const auto steps = static_cast<int64_t>(std::llround((script.end_time_s() - robot.time_s()) / robot.step_s()));
  Eigen::Vector3d last = robot.true_pose().translation();
  double sum_sq = 0.0;
  bool bumper_was = false;
  double bumper_released_s = -1e9;  // a hit counts after 0.25 s released (switch bounce)
  for (int64_t i = 0; i < steps; ++i) {
    const WheelCommand cmd = script.CommandAt(robot.time_s());
    const vehicle::RobotStepResult step = robot.Step(cmd);
    if (!step.ok) {
      r.ok = false;
      r.error = step.error;
      break;
    }
    ++r.steps;
    const Eigen::Isometry3d X = robot.true_pose();
    r.distance_m += (X.translation() - last).head<2>().norm();
    last = X.translation();
    if (step.imu) filter.AddImu(*step.imu);
    if (step.encoders) filter.AddEncoders(*step.encoders);
    if (step.gps) filter.AddGps(*step.gps);
    if (step.bumper) {
      if (step.bumper->pressed && !bumper_was && step.t_s - bumper_released_s >= 0.25) ++r.bumper_hits;
      if (!step.bumper->pressed && bumper_was) bumper_released_s = step.t_s;
      bumper_was = step.bumper->pressed;
    }
    if (!step.has_reading()) continue;
    const PoseEstimate est = filter.Estimate();
    const double err = (est.X_WV.translation() - X.translation()).head<2>().norm();
    r.max_position_error_m = std::max(r.max_position_error_m, err);
    sum_sq += err * err;
    const double speed = robot.true_velocity_W().dot(X.linear().col(0));
    r.log.Append(step, X, speed, est, cmd);
  }
  r.sim_time_s = robot.time_s();
  r.final_true_X_WV = robot.true_pose();
  r.final_estimate = filter.Estimate();
  r.final_position_error_m =
      (r.final_estimate.X_WV.translation() - r.final_true_X_WV.translation()).head<2>().norm();
  if (r.log.row_count() > 0) r.rms_position_error_m = std::sqrt(sum_sq / r.log.row_count());
  return r;
}

}  // namespace lagr::tools
