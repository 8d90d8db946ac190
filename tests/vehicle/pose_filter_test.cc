// The pose filter: in the loop over a 100 m drive with default noise (error
// under 1 m throughout), and on synthetic data (heading recovered from GPS over
// motion; dead reckoning through a GPS dropout).
#include "perception/pose/pose_filter.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "tests/vehicle/vehicle_test_helpers.h"
#include "tools/drive/scripted_drive.h"

namespace lagr::vehicle {
using perception::PoseFilter;
using tools::ScriptedDriveResult;
using tools::RunScriptedDrive;
namespace {

TEST(PoseFilterTest, PositionErrorStaysUnderOneMetreOverA100MetreDrive) {
  sim::World w = testing::FlatWorld(60.0);
  w.course.start_m = Eigen::Vector2d(-40.0, -40.0);
  w.course.start_yaw_rad = 0.0;
  testing::RobotWorld rw(w);
  SimulatedRobot robot(rw.world, rw.heightfield, testing::DefaultVehicleConfig(), testing::DefaultSensorConfig(),
                       2024);
  // Straight, a left arc, straight, a right arc, straight: just over 100 m.
  const auto script = testing::Script("0,1.2,1.2\n20,0.8,1.2\n50,1.2,1.2\n68,1.2,0.8\n78,1.2,1.2\n93,0,0\n");
  const ScriptedDriveResult r = RunScriptedDrive(robot, script, testing::DefaultPoseFilterOptions());
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_GT(r.distance_m, 100.0) << "final pose " << r.final_true_X_WV.translation().transpose();
  EXPECT_LT(r.max_position_error_m, 1.0) << "rms " << r.rms_position_error_m << " m, final "
                                         << r.final_position_error_m << " m over " << r.distance_m << " m";
}

// Synthetic straight drive at 1 m/s along heading `yaw`, perfect sensors at
// their default rates; the filter starts `yaw_error` off.
PoseFilter RunSynthetic(double yaw, double yaw_error, double seconds, double gps_off_from_s = 1e9) {
  PoseFilter f;
  Eigen::Isometry3d X0 = Eigen::Isometry3d::Identity();
  X0.linear() = Eigen::AngleAxisd(yaw + yaw_error, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  f.Initialize(0.0, X0);
  const int ticks_per_rev = 1024;
  const double r = 0.2;
  for (int k = 1; k <= static_cast<int>(seconds * 120); ++k) {
    const double t = k / 120.0;
    ImuSample imu;
    imu.t_s = t;
    imu.accel_mps2 = Eigen::Vector3d(0, 0, 9.81);
    f.AddImu(imu);
    if (k % 2 == 0) {
      WheelEncoders e;
      e.t_s = t;
      e.ticks_per_rev = ticks_per_rev;
      e.wheel_radius_m = r;
      e.left_ticks = e.right_ticks = static_cast<int64_t>(std::floor(t / (2 * std::numbers::pi * r) * ticks_per_rev));
      f.AddEncoders(e);
    }
    if (k % 24 == 0) {
      GpsFix g;
      g.t_s = t;
      g.valid = t < gps_off_from_s;
      g.east_m = t * std::cos(yaw);
      g.north_m = t * std::sin(yaw);
      g.sigma_m = 0.3;
      f.AddGps(g);
    }
  }
  return f;
}

TEST(PoseFilterTest, HeadingIsRecoveredFromGpsOverMotion) {
  const double yaw = 0.7;
  const PoseFilter f = RunSynthetic(yaw, 10.0 * std::numbers::pi / 180.0, 30.0);
  const double err_deg = std::abs(std::remainder(f.Estimate().yaw_rad - yaw, 2 * std::numbers::pi)) * 180 /
                         std::numbers::pi;
  EXPECT_LT(err_deg, 2.0) << "heading error after 30 m";
  EXPECT_NEAR(f.Estimate().speed_mps, 1.0, 0.03);
  const Eigen::Vector2d p = f.Estimate().X_WV.translation().head<2>();
  EXPECT_LT((p - 30.0 * Eigen::Vector2d(std::cos(yaw), std::sin(yaw))).norm(), 0.3);
}

TEST(PoseFilterTest, DeadReckonsThroughAGpsDropout) {
  const double yaw = -0.3;
  const PoseFilter f = RunSynthetic(yaw, 0.0, 40.0, /*gps_off_from_s=*/20.0);
  const Eigen::Vector2d p = f.Estimate().X_WV.translation().head<2>();
  EXPECT_LT((p - 40.0 * Eigen::Vector2d(std::cos(yaw), std::sin(yaw))).norm(), 0.5)
      << "after 20 s on encoders and gyro alone";
  EXPECT_GT(f.Estimate().covariance_xy_yaw(0, 0), f.options().position_sigma_mps * f.options().position_sigma_mps * 10)
      << "uncertainty grows while GPS is out";
}

TEST(PoseFilterTest, MisuseBeforeInitializeThrows) {
  PoseFilter f;
  GpsFix g;
  g.t_s = 1.0;
  EXPECT_THROW(f.AddGps(g), std::logic_error);
}

}  // namespace
}  // namespace lagr::vehicle
