#include "tools/common/euler_angles.h"

#include <algorithm>
#include <cmath>

namespace lagr {

EulerAnglesZyx EulerAnglesZyxOf(const Eigen::Matrix3d& R) {
  EulerAnglesZyx a;
  a.yaw_rad = std::atan2(R(1, 0), R(0, 0));
  a.pitch_rad = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  a.roll_rad = std::atan2(R(2, 1), R(2, 2));
  return a;
}

}  // namespace lagr
