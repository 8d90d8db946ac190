// The pose filter: in the loop over a 100 m drive with default noise (error
// under 1 m throughout), and on synthetic data (heading recovered from GPS over
// motion; dead reckoning through a GPS dropout).
#include "perception/pose/pose_filter.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>

#include <gtest/gtest.h>

#include "tests/vehicle/vehicle_test_helpers.h"
#include "tools/drive/scripted_drive.h"

namespace lagr::vehicle {
using perception::PoseFilter;
using perception::PoseFilterOptions;
using tools::ScriptedDriveResult;
using tools::RunScriptedDrive;
namespace {

// Flat dirt, [-60, 60]^2 m, the course starting at `start` heading `yaw_rad`.
testing::RobotWorld FlatCourse(const Eigen::Vector2d& start, double yaw_rad) {
  sim::World w = testing::FlatWorld(60.0);
  w.course.start_m = start;
  w.course.start_yaw_rad = yaw_rad;
  return testing::RobotWorld(w);
}

TEST(PoseFilterTest, PositionErrorStaysUnderOneMetreOverA100MetreDrive) {
  const testing::RobotWorld rw = FlatCourse({-40.0, -40.0}, 0.0);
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

double Deg(double rad) { return rad * 180.0 / std::numbers::pi; }
double Yaw(const Eigen::Matrix3d& R) { return std::atan2(R(1, 0), R(0, 0)); }
double Pitch(const Eigen::Matrix3d& R) { return std::asin(std::clamp(-R(2, 0), -1.0, 1.0)); }
double Roll(const Eigen::Matrix3d& R) { return std::atan2(R(2, 1), R(2, 2)); }

// The filter in the loop with the simulated GPS, INS and encoders, and after
// each step the truth beside its estimate.
struct FilterInTheLoop {
  FilterInTheLoop(SimulatedRobot& r, const Eigen::Isometry3d& X_WV_believed,
                  const PoseFilterOptions& options = testing::DefaultPoseFilterOptions())
      : robot(r), filter(options) {
    filter.Initialize(robot.time_s(), X_WV_believed);
  }
  // Plays `script` (times from now); `each` sees the errors after every step.
  void Play(const tools::WheelCommandScript& script,
            const std::function<void(double t_s, double yaw_err_deg, double roll_err_deg, double pitch_err_deg)>& each) {
    const double t0 = robot.time_s();
    while (robot.time_s() - t0 < script.end_time_s()) {
      const RobotStepResult step = robot.Step(script.CommandAt(robot.time_s() - t0));
      ASSERT_TRUE(step.ok) << step.error;
      if (step.imu) filter.AddImu(*step.imu);
      if (step.encoders) filter.AddEncoders(*step.encoders);
      if (step.gps) filter.AddGps(*step.gps);
      const Eigen::Matrix3d R = robot.true_pose().linear(), E = filter.Estimate().X_WV.linear();
      const double yaw_err = std::abs(Deg(std::remainder(filter.Estimate().yaw_rad - Yaw(R), 2 * std::numbers::pi)));
      each(robot.time_s(), yaw_err, std::abs(Deg(Roll(E) - Roll(R))), std::abs(Deg(Pitch(E) - Pitch(R))));
    }
  }
  SimulatedRobot& robot;
  PoseFilter filter;
};

// Up and down a 15 deg ramp, turning on it and across it as a side slope, with
// the default noise: the heading stays within 4 deg of the truth (2.6 seen: the
// quarter turns on the grade), roll within 2.5 deg and pitch within 4 deg (3.3
// seen: the INS's levelling lags the pitch changes at the foot of the ramp and
// the accelerations), position within 1 m.
TEST(PoseFilterTest, HeadingAndAttitudeOnA15DegreeGrade) {
  sim::World w = testing::FlatWorld(30.0);
  sim::RampSpec ramp;
  ramp.start_m = Eigen::Vector2d(0.0, 0.0);
  ramp.heading_rad = 0.0;
  ramp.length_m = 12.0;
  ramp.width_m = 40.0;  // |y| <= 20, rising along +x from x = 0 to 12, then a plateau
  ramp.slope_rad = 15.0 * std::numbers::pi / 180.0;
  w.terrain.ramps.push_back(ramp);
  w.course.start_m = Eigen::Vector2d(-4.0, -8.0);
  testing::RobotWorld rw(w);
  SimulatedRobot robot(rw.world, rw.heightfield, testing::DefaultVehicleConfig(), testing::DefaultSensorConfig(), 7);
  FilterInTheLoop loop(robot, robot.true_pose());
  // Up the slope 10 s, a quarter turn left on it, 10 s across it (the side
  // slope, uphill on the right), a quarter turn left, down 9 s, an arc on the flat.
  const auto script = testing::Script(
      "0,1.0,1.0\n10,-0.5,0.5\n12.2,1.0,1.0\n22,-0.5,0.5\n24.2,1.0,1.0\n33,0.7,1.0\n40,0,0\n");
  double max_yaw = 0.0, max_roll = 0.0, max_pitch = 0.0, max_true_roll = 0.0, max_true_pitch = 0.0, max_pos = 0.0;
  loop.Play(script, [&](double, double yaw_err, double roll_err, double pitch_err) {
    max_yaw = std::max(max_yaw, yaw_err);
    max_roll = std::max(max_roll, roll_err);
    max_pitch = std::max(max_pitch, pitch_err);
    const Eigen::Matrix3d R = robot.true_pose().linear();
    max_true_roll = std::max(max_true_roll, std::abs(Deg(Roll(R))));
    max_true_pitch = std::max(max_true_pitch, std::abs(Deg(Pitch(R))));
    max_pos = std::max(max_pos, (loop.filter.Estimate().X_WV.translation() - robot.true_pose().translation())
                                    .head<2>()
                                    .norm());
  });
  std::printf("on the grade (true roll up to %.1f deg, pitch up to %.1f deg): max error heading %.2f deg, "
              "roll %.2f deg, pitch %.2f deg, position %.2f m; ended at (%.1f, %.1f, %.1f)\n",
              max_true_roll, max_true_pitch, max_yaw, max_roll, max_pitch, max_pos,
              robot.true_pose().translation().x(), robot.true_pose().translation().y(),
              robot.true_pose().translation().z());
  EXPECT_GT(max_true_pitch, 13.0) << "never on the grade";
  EXPECT_GT(max_true_roll, 13.0) << "never across the grade";
  EXPECT_LT(max_yaw, 4.0);
  EXPECT_LT(max_roll, 2.5);
  EXPECT_LT(max_pitch, 4.0);
  EXPECT_LT(max_pos, 1.0);
  EXPECT_EQ(loop.filter.health().heading_resets, 0);
}

// Drives off the side of a raised block `height_m` high, 45 deg across its
// edge at y = 4, at 1 m/s, and on along the ground (straight, then an arc).
struct FallResult {
  double fall_t_s = -1.0;              // the footprint centre passed the edge
  double error_after_fall_deg = 0.0;   // largest heading error in the 3 s after
  double recovered_after_s = 1e9;      // from the fall to the last heading error over 5 deg
  double final_tilt_deg = 0.0;         // the truth's up axis from the vertical
  double final_tilt_error_deg = 0.0;   // the estimate's tilt against it
  int heading_resets = 0;
};
FallResult FallOffABlock(double height_m) {
  sim::World w = testing::FlatWorld(30.0);
  sim::RampSpec block;  // a 0.25 m ramp as steep as the height asks: a cliff, then the top
  block.start_m = Eigen::Vector2d(0.0, 0.0);
  block.heading_rad = 0.0;
  block.length_m = 0.25;
  block.width_m = 8.0;  // the top: x in [0.25, 30], |y| <= 4
  block.slope_rad = std::atan(height_m / block.length_m);
  w.terrain.ramps.push_back(block);
  w.course.start_m = Eigen::Vector2d(8.0, 0.0);
  w.course.start_yaw_rad = 0.75 * std::numbers::pi;  // north-west: off the side at y = 4, x = 4
  testing::RobotWorld rw(w);
  SimulatedRobot robot(rw.world, rw.heightfield, testing::DefaultVehicleConfig(), testing::DefaultSensorConfig(), 11);
  FallResult r;
  FilterInTheLoop loop(robot, robot.true_pose());
  double last_bad_t = -1.0;
  loop.Play(testing::Script("0,1.0,1.0\n18,0.7,1.0\n30,0,0\n"), [&](double t, double err, double, double) {
    if (r.fall_t_s < 0.0 && robot.true_pose().translation().y() > 4.0) r.fall_t_s = t;
    if (r.fall_t_s >= 0.0 && t < r.fall_t_s + 3.0) r.error_after_fall_deg = std::max(r.error_after_fall_deg, err);
    if (err > 5.0) last_bad_t = t;
  });
  const PoseFilter& filter = loop.filter;
  if (r.fall_t_s >= 0.0) r.recovered_after_s = std::max(0.0, last_bad_t - r.fall_t_s);
  const auto tilt_deg = [](const Eigen::Matrix3d& R) { return Deg(std::acos(std::clamp(R(2, 2), -1.0, 1.0))); };
  r.final_tilt_deg = tilt_deg(robot.true_pose().linear());
  r.final_tilt_error_deg = std::abs(tilt_deg(filter.Estimate().X_WV.linear()) - r.final_tilt_deg);
  r.heading_resets = filter.health().heading_resets;
  std::printf("off a %.1f m block: fell at %.2f s, heading error in the 3 s after %.1f deg, within 5 deg for good "
              "%.1f s after the fall; final tilt %.1f deg (estimate %.1f deg off it); heading resets %d\n",
              height_m, r.fall_t_s, r.error_after_fall_deg, r.recovered_after_s, r.final_tilt_deg,
              r.final_tilt_error_deg, r.heading_resets);
  return r;
}

// After a fall the heading comes back to the truth while the vehicle drives
// on: within 20 s of the fall it stays within 5 deg. The vehicle lands on its
// wheels only from low blocks (0.5 and 0.6 m at 45 deg and 1 m/s): from 1 m
// and more it lands on its side or roof whatever the speed and angle (the
// short 0.45 m wheelbase noses over the edge), and then the estimate's tilt
// must show it, so that the navigator ends the run as tipped instead of
// driving on.
TEST(PoseFilterTest, HeadingComesBackAfterAFallOffARaisedBlock) {
  for (const double height_m : {0.5, 0.6}) {
    const FallResult r = FallOffABlock(height_m);
    ASSERT_GE(r.fall_t_s, 0.0) << "never fell off the " << height_m << " m block";
    EXPECT_GT(r.error_after_fall_deg, 2.0) << "the fall should throw the heading off";
    ASSERT_LT(r.final_tilt_deg, 20.0) << "landed on its side or roof";
    EXPECT_LT(r.recovered_after_s, 20.0) << "off the " << height_m << " m block";
  }
  for (const double height_m : {1.0, 1.5, 1.9}) {
    const FallResult r = FallOffABlock(height_m);
    ASSERT_GE(r.fall_t_s, 0.0) << "never fell off the " << height_m << " m block";
    EXPECT_GT(r.final_tilt_deg, 60.0) << "the model now lands upright from " << height_m << " m: test its heading";
    EXPECT_LT(r.final_tilt_error_deg, 10.0) << "the estimate does not see the vehicle on its side or roof";
  }
}

// A heading far off (150 deg, as after a fall that turned the vehicle, or
// 90 deg) is beyond the EKF's linearization; the track check turns it back
// within a few metres of driving. Without the check (track_reset_deg 180)
// it is still far off after 30 s.
TEST(PoseFilterTest, HeadingFarOffComesBackFromTheGpsTrack) {
  for (const double off_deg : {150.0, 90.0, -120.0}) {
    double recovered_t[2] = {1e9, 1e9}, final_err[2] = {0, 0};
    int resets[2] = {0, 0};
    for (int with_check = 0; with_check < 2; ++with_check) {
      const testing::RobotWorld rw = FlatCourse({-30.0, -30.0}, 0.3);
      SimulatedRobot robot(rw.world, rw.heightfield, testing::DefaultVehicleConfig(), testing::DefaultSensorConfig(),
                           5);
      PoseFilterOptions options = testing::DefaultPoseFilterOptions();
      if (!with_check) options.track_reset_deg = 180.0;
      Eigen::Isometry3d X0 = robot.true_pose();
      X0.linear() = Eigen::AngleAxisd(off_deg * std::numbers::pi / 180.0, Eigen::Vector3d::UnitZ()) * X0.linear();
      FilterInTheLoop loop(robot, X0, options);
      double last_bad_t = 0.0, err = 0.0;
      loop.Play(testing::Script("0,1.0,1.0\n15,0.7,1.0\n25,1.0,1.0\n30,0,0\n"),
                [&](double t, double yaw_err, double, double) {
                  err = yaw_err;
                  if (err > 5.0) last_bad_t = t;
                });
      const PoseFilter& filter = loop.filter;
      recovered_t[with_check] = last_bad_t;
      final_err[with_check] = err;
      resets[with_check] = filter.health().heading_resets;
    }
    std::printf("%.0f deg off: with the track check within 5 deg for good from %.1f s (%d resets); "
                "without it from %.1f s, %.1f deg off at 30 s\n",
                off_deg, recovered_t[1], resets[1], recovered_t[0], final_err[0]);
    EXPECT_LT(recovered_t[1], 12.0) << off_deg << " deg off";
    EXPECT_GE(resets[1], 1);
    EXPECT_EQ(resets[0], 0);
  }
}

TEST(PoseFilterTest, MisuseBeforeInitializeThrows) {
  PoseFilter f;
  GpsFix g;
  g.t_s = 1.0;
  EXPECT_THROW(f.AddGps(g), std::logic_error);
}

}  // namespace
}  // namespace lagr::vehicle
