#include "tools/common/euler_angles.h"

#include <cmath>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

namespace lagr {
namespace {

Eigen::Matrix3d Zyx(double yaw, double pitch, double roll) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

// The angles a rotation was built from come back, within rounding.
TEST(EulerAnglesTest, RecoverTheAnglesARotationWasBuiltFrom) {
  for (const auto& [yaw, pitch, roll] : {std::tuple{0.3, -0.4, 0.2}, std::tuple{-2.9, 1.2, -3.0},
                                         std::tuple{1.7, 0.0, 0.0}, std::tuple{0.0, -1.5, 0.7}}) {
    const EulerAnglesZyx a = EulerAnglesZyxOf(Zyx(yaw, pitch, roll));
    EXPECT_NEAR(a.yaw_rad, yaw, 1e-12) << "built from " << yaw << ", " << pitch << ", " << roll;
    EXPECT_NEAR(a.pitch_rad, pitch, 1e-12);
    EXPECT_NEAR(a.roll_rad, roll, 1e-12);
  }
}

// The signs the header states: nose down is positive pitch, right side down
// positive roll.
TEST(EulerAnglesTest, NoseDownAndRightSideDownArePositive) {
  const Eigen::Matrix3d nose_down = Zyx(0.0, 0.2, 0.0);
  EXPECT_LT((nose_down * Eigen::Vector3d::UnitX()).z(), 0.0);
  EXPECT_NEAR(EulerAnglesZyxOf(nose_down).pitch_rad, 0.2, 1e-12);
  const Eigen::Matrix3d right_down = Zyx(0.0, 0.0, 0.2);
  EXPECT_LT((right_down * -Eigen::Vector3d::UnitY()).z(), 0.0);
  EXPECT_NEAR(EulerAnglesZyxOf(right_down).roll_rad, 0.2, 1e-12);
}

}  // namespace
}  // namespace lagr
