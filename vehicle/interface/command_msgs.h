// The robot's interface: commands the onboard software sends, and its own
// estimate of where it is. See sensor_msgs.h for frame and unit conventions.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace lagr {

// Left and right wheel ground-speed set-points for the skid-steer drive.
struct WheelCommand {
  double t_s = 0.0;
  double left_mps = 0.0;
  double right_mps = 0.0;
};

// The pose filter's output: the only pose the onboard software may use.
struct PoseEstimate {
  double t_s = 0.0;
  Eigen::Isometry3d X_WV = Eigen::Isometry3d::Identity();
  double yaw_rad = 0.0;               // heading of X_WV, for convenience
  double speed_mps = 0.0;             // forward speed
  double yaw_rate_radps = 0.0;
  Eigen::Matrix3d covariance_xy_yaw = Eigen::Matrix3d::Identity();  // of (east, north, yaw)
};

}  // namespace lagr
