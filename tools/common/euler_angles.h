// Z-Y-X Euler angles of a body frame B in a world frame W (z up): yaw about
// z, then pitch about the new y, then roll about the new x, so that
// R_WB = Rz(yaw) Ry(pitch) Rx(roll). Roll is positive with B's right side
// (its -y) down, pitch with its nose (+x) down. Pitch lies in [-pi/2, pi/2].
#pragma once

#include <Eigen/Core>

namespace lagr {

struct EulerAnglesZyx {
  double roll_rad = 0.0;
  double pitch_rad = 0.0;
  double yaw_rad = 0.0;
};

EulerAnglesZyx EulerAnglesZyxOf(const Eigen::Matrix3d& R_WB);

}  // namespace lagr
