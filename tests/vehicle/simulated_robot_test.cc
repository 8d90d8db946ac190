// The SimulatedRobot facade: sensor rates on the simulation clock, encoders
// against true distance, bumper and IR against a barrier, sensor noise in the
// loop, divergence as an error value, Reset, and byte-identical trajectories.
#include "vehicle/model/simulated_robot.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "tests/vehicle/vehicle_test_helpers.h"
#include "sim/world/world_loader.h"
#include "tools/drive/scripted_drive.h"

namespace lagr::vehicle {
using tools::ScriptedDriveResult;
using tools::RunScriptedDrive;
using tools::WheelCommandScript;
namespace {

using testing::RobotWorld;

sim::World FlatCourse(double start_x_m = 0.0) {
  sim::World w = testing::FlatWorld();
  w.course.start_m = Eigen::Vector2d(start_x_m, 0.0);
  w.course.start_yaw_rad = 0.0;
  return w;
}

struct Counts {
  int gps = 0, imu = 0, encoders = 0, ir = 0, bumper = 0, motors = 0;
};

TEST(SimulatedRobotTest, EachSensorReportsAtItsRate) {
  RobotWorld rw(FlatCourse());
  const SensorConfig sensors = testing::DefaultSensorConfig();
  SimulatedRobot robot(rw.world, rw.heightfield, testing::DefaultVehicleConfig(), sensors, 1);
  Counts n;
  double last_gps_t = 0.0;
  while (robot.time_s() < 10.0 - 1e-9) {
    const RobotStepResult r = robot.Step({robot.time_s(), 0.5, 0.5});
    ASSERT_TRUE(r.ok) << r.error;
    if (r.gps) {
      ++n.gps;
      EXPECT_NEAR(r.gps->t_s - last_gps_t, 1.0 / sensors.gps.rate_hz, robot.step_s() + 1e-9);
      last_gps_t = r.gps->t_s;
    }
    n.imu += r.imu ? 1 : 0;
    n.encoders += r.encoders ? 1 : 0;
    n.ir += r.ir ? 1 : 0;
    n.bumper += r.bumper ? 1 : 0;
    n.motors += r.motors ? 1 : 0;
  }
  EXPECT_EQ(n.gps, static_cast<int>(std::lround(10 * sensors.gps.rate_hz)));
  EXPECT_EQ(n.imu, static_cast<int>(std::lround(10 * sensors.imu.rate_hz)));
  EXPECT_EQ(n.encoders, static_cast<int>(std::lround(10 * sensors.encoders.rate_hz)));
  EXPECT_EQ(n.ir, static_cast<int>(std::lround(10 * sensors.ir.rate_hz)));
  EXPECT_EQ(n.bumper, static_cast<int>(std::lround(10 * sensors.bumper.rate_hz)));
  EXPECT_EQ(n.motors, static_cast<int>(std::lround(10 * sensors.motors.rate_hz)));
}

TEST(SimulatedRobotTest, EncodersIntegrateToTrueDistanceWithoutSlip) {
  RobotWorld rw(FlatCourse(-10.0));
  SimulatedRobot robot(rw.world, rw.heightfield, testing::DefaultVehicleConfig(), testing::DefaultSensorConfig(), 1);
  std::optional<WheelEncoders> first, last;
  double distance = 0.0;
  Eigen::Vector3d p = robot.true_pose().translation();
  while (robot.time_s() < 16.0) {
    const RobotStepResult r = robot.Step({robot.time_s(), 1.0, 1.0});
    ASSERT_TRUE(r.ok) << r.error;
    if (r.encoders && !first) first = r.encoders;
    if (first) {
      distance += (robot.true_pose().translation() - p).head<2>().norm();
    }
    p = robot.true_pose().translation();
    if (r.encoders) last = r.encoders;
  }
  ASSERT_TRUE(first && last);
  const double per_tick = 2.0 * std::numbers::pi * last->wheel_radius_m / last->ticks_per_rev;
  const double encoder_distance =
      0.5 * static_cast<double>(last->left_ticks - first->left_ticks + last->right_ticks - first->right_ticks) *
      per_tick;
  EXPECT_GT(distance, 14.0);
  EXPECT_NEAR(encoder_distance, distance, 0.02 * distance) << "true " << distance << " m";
}

TEST(SimulatedRobotTest, BarrierPressesBumperAndStallsTheMotors) {
  sim::World w = FlatCourse(0.0);
  testing::AddBarrier(w, 2.0);
  RobotWorld rw(w);
  SimulatedRobot robot(rw.world, rw.heightfield, testing::DefaultVehicleConfig(), testing::DefaultSensorConfig(), 1);
  double first_contact_t = -1, first_press_t = -1, ir_min = 1e9, current_min = 1e9;
  int64_t ticks_start = 0, ticks_end = 0;
  while (robot.time_s() < 6.0) {
    const RobotStepResult r = robot.Step({robot.time_s(), 1.0, 1.0});
    ASSERT_TRUE(r.ok) << r.error;
    if (first_contact_t < 0 && robot.vehicle().ComputeObstacleContact()) first_contact_t = r.t_s;
    if (r.bumper && r.bumper->pressed && first_press_t < 0) first_press_t = r.t_s;
    if (r.ir) ir_min = std::min(ir_min, r.ir->left_range_m);
    if (r.motors && robot.time_s() > 4.0) current_min = std::min(current_min, r.motors->left_current_a);
    if (r.encoders && std::abs(r.t_s - 4.0) < 0.01) ticks_start = r.encoders->left_ticks;
    if (r.encoders) ticks_end = r.encoders->left_ticks;
  }
  const double x_front = robot.true_pose().translation().x() + 0.5 * robot.vehicle_config().body.length_m;
  ASSERT_GT(first_contact_t, 0.0) << "never touched the barrier";
  EXPECT_GT(first_press_t, 0.0) << "the bumper reading never pressed";
  EXPECT_LT(first_press_t - first_contact_t, 0.1) << "contact at " << first_contact_t << " s, reading at "
                                                  << first_press_t << " s";
  EXPECT_LT(x_front, 2.0) << "passed into the barrier";
  EXPECT_LT(ir_min, 0.1) << "IR never saw the barrier closer than " << ir_min << " m";
  // On dirt the tyres hold more than the motors push: the motors stall at
  // their torque limit and the wheels nearly stop.
  const double wheel_speed = static_cast<double>(ticks_end - ticks_start) / 2.0 *
                             (2.0 * std::numbers::pi * 0.2 / 1024.0);
  EXPECT_LT(wheel_speed, 0.1) << "wheel surface speed while stalled, m/s";
  const DriveConfig& d = robot.vehicle_config().drive;
  EXPECT_NEAR(current_min, d.max_torque_nm / d.motor_torque_constant_nm_per_a, 1.0)
      << "stalled motors draw their torque-limit current";
}

TEST(SimulatedRobotTest, LowFrictionSlopeSpinsTheWheels) {
  sim::World w = FlatCourse(-2.0);
  w.materials[0].friction = 0.2;  // wet clay: 0.2 mu N is less than the slope's pull
  testing::AddRamp(w, 0.0, 15.0);
  RobotWorld rw(w);
  SimulatedRobot robot(rw.world, rw.heightfield, testing::DefaultVehicleConfig(), testing::DefaultSensorConfig(), 1);
  double slip_max = 0.0, max_x = -1e9;
  std::optional<WheelEncoders> last;
  while (robot.time_s() < 15.0) {
    const RobotStepResult r = robot.Step({robot.time_s(), 1.0, 1.0});
    ASSERT_TRUE(r.ok) << r.error;
    if (r.motors) slip_max = std::max(slip_max, r.motors->slip);
    if (r.encoders) last = r.encoders;
    max_x = std::max(max_x, robot.true_pose().translation().x());
  }
  ASSERT_TRUE(last);
  const double encoder_m = 0.5 * static_cast<double>(last->left_ticks + last->right_ticks) *
                           (2.0 * std::numbers::pi * last->wheel_radius_m / last->ticks_per_rev);
  const double progress_m = max_x + 2.0;
  EXPECT_LT(max_x, 3.0) << "climbed a 15 deg slope on mu = 0.2";
  EXPECT_GT(encoder_m, 2.0 * progress_m) << "encoders " << encoder_m << " m, progress " << progress_m << " m";
  EXPECT_GT(slip_max, 0.5);
}

TEST(SimulatedRobotTest, IrRangesMatchTheDistanceToABarrier) {
  sim::World w = FlatCourse(0.0);
  testing::AddBarrier(w, 1.6);  // face at 1.575 m, bumper face at 0.6 m: 0.975 m
  RobotWorld rw(w);
  const SensorConfig sensors = testing::DefaultSensorConfig();
  SimulatedRobot robot(rw.world, rw.heightfield, testing::DefaultVehicleConfig(), sensors, 4);
  std::vector<double> ranges;
  while (robot.time_s() < 5.0) {
    const RobotStepResult r = robot.Step({robot.time_s(), 0.0, 0.0});
    if (r.ir && robot.time_s() > 0.5) ranges.push_back(r.ir->left_range_m);
  }
  ASSERT_FALSE(ranges.empty());
  double mean = 0;
  for (double x : ranges) mean += x;
  mean /= static_cast<double>(ranges.size());
  const double x_face = robot.true_pose().translation().x() + 0.5 * robot.vehicle_config().body.length_m + 0.005;
  const double expected = (1.575 - x_face) / std::cos(sensors.ir.outward_angle_deg * std::numbers::pi / 180.0);
  EXPECT_NEAR(mean, expected, 0.02) << ranges.size() << " readings";
}

TEST(SimulatedRobotTest, InsNoiseAtRestInTheLoopMatchesSigma) {
  RobotWorld rw(FlatCourse());
  SensorConfig sensors = testing::DefaultSensorConfig();
  SimulatedRobot robot(rw.world, rw.heightfield, testing::DefaultVehicleConfig(), sensors, 8);
  std::vector<double> gz;
  while (robot.time_s() < 60.0) {
    const RobotStepResult r = robot.Step({robot.time_s(), 0.0, 0.0});
    if (r.imu && robot.time_s() > 1.0) gz.push_back(r.imu->gyro_radps.z());
  }
  double mean = 0, var = 0;
  for (double x : gz) mean += x;
  mean /= static_cast<double>(gz.size());
  for (double x : gz) var += (x - mean) * (x - mean);
  const double sd = std::sqrt(var / static_cast<double>(gz.size() - 1));
  EXPECT_NEAR(sd, sensors.imu.gyro_sigma_radps, 0.1 * sensors.imu.gyro_sigma_radps) << gz.size() << " samples";
}

TEST(SimulatedRobotTest, DivergenceIsAnErrorValueNotAHang) {
  RobotWorld rw(FlatCourse());
  sim::PhysicsOptions physics;
  physics.max_speed_mps = 0.5;  // an "explosion" threshold the vehicle will cross
  SimulatedRobot robot(rw.world, rw.heightfield, testing::DefaultVehicleConfig(), testing::DefaultSensorConfig(), 1,
                       physics);
  RobotStepResult r;
  int steps = 0;
  while (steps < 10000 && (r = robot.Step({robot.time_s(), 1.3, 1.3})).ok) ++steps;
  ASSERT_FALSE(r.ok) << "no error after " << steps << " steps";
  EXPECT_NE(r.error.find("exploded"), std::string::npos) << r.error;
  EXPECT_FALSE(r.has_reading());
  EXPECT_FALSE(robot.Step({robot.time_s(), 0, 0}).ok) << "a failed run stays failed";
}

// The test hook a course uses to provoke a failure: a NaN velocity on the real
// Bullet bodies fails the next step, and a reset (the next run) builds a fresh
// physics world that steps again.
TEST(SimulatedRobotTest, ANanVelocityFailsTheStepAndAResetRecovers) {
  RobotWorld rw(FlatCourse());
  SimulatedRobot robot(rw.world, rw.heightfield, testing::DefaultVehicleConfig(), testing::DefaultSensorConfig(), 1);
  for (int k = 0; k < 240; ++k) ASSERT_TRUE(robot.Step({robot.time_s(), 1.0, 1.0}).ok);
  robot.ProvokePhysicsFaultForTesting();
  const RobotStepResult r = robot.Step({robot.time_s(), 1.0, 1.0});
  ASSERT_FALSE(r.ok);
  EXPECT_NE(r.error.find("a body's state became NaN or infinite"), std::string::npos) << r.error;
  robot.Reset(robot.CourseStartPose());
  for (int k = 0; k < 240; ++k) ASSERT_TRUE(robot.Step({robot.time_s(), 1.0, 1.0}).ok) << "step " << k;
  EXPECT_TRUE(robot.true_pose().translation().allFinite());
}

std::string DriveLog(const RobotWorld& rw, uint64_t seed) {
  SimulatedRobot robot(rw.world, rw.heightfield, testing::DefaultVehicleConfig(), testing::DefaultSensorConfig(), seed);
  const auto script = testing::Script("0,1.2,1.2\n4,1.2,0.4\n7,-0.5,0.5\n9,1.0,1.0\n12,0,0\n");
  const ScriptedDriveResult r = RunScriptedDrive(robot, script, testing::DefaultPoseFilterOptions());
  EXPECT_TRUE(r.ok) << r.error;
  return r.log.text();
}

TEST(SimulatedRobotTest, SameWorldAndSeedGiveByteIdenticalTrajectories) {
  sim::World w = FlatCourse(-5.0);
  testing::AddVegetation(w, 2.0, 6.0, true);
  RobotWorld rw(w);
  const std::string a = DriveLog(rw, 42);
  const std::string b = DriveLog(rw, 42);
  const std::string c = DriveLog(rw, 43);
  EXPECT_GT(a.size(), 10000u);
  EXPECT_TRUE(a == b) << "two runs with seed 42 differ";
  EXPECT_FALSE(a == c) << "seed 43 should draw different noise";
}

TEST(SimulatedRobotTest, ResetStartsAFreshIdenticalRun) {
  RobotWorld rw(FlatCourse());
  SimulatedRobot robot(rw.world, rw.heightfield, testing::DefaultVehicleConfig(), testing::DefaultSensorConfig(), 5);
  auto drive = [&robot]() {
    for (int i = 0; i < 1200; ++i) robot.Step({robot.time_s(), 1.0, 0.6});
    return robot.true_pose();
  };
  const Eigen::Isometry3d first = drive();
  robot.Reset(robot.CourseStartPose());
  EXPECT_EQ(robot.time_s(), 0.0);
  EXPECT_EQ(robot.run_index(), 1);
  EXPECT_LT((robot.true_pose().translation() - Eigen::Vector3d::Zero()).head<2>().norm(), 1e-9);
  const Eigen::Isometry3d second = drive();
  EXPECT_TRUE(first.matrix() == second.matrix()) << "physics of run 2 differs from run 1:\n"
                                                  << first.matrix() << "\nvs\n"
                                                  << second.matrix();
}

}  // namespace
}  // namespace lagr::vehicle

namespace lagr::vehicle {
namespace {

// The README's first command: assets/commands/field_drive.csv on worlds/field.yaml
// goes round the barrier, through the tall grass, and ends at the goal.
TEST(SimulatedRobotTest, FieldDriveReachesTheGoalRoundTheBarrier) {
  const sim::World world = sim::LoadWorld(LAGR_SOURCE_DIR "/worlds/field.yaml");
  const sim::Heightfield heightfield = sim::Heightfield::Build(world);
  SimulatedRobot robot(world, heightfield, testing::DefaultVehicleConfig(), testing::DefaultSensorConfig(),
                       world.course.seed);
  const auto script = WheelCommandScript::LoadFile(LAGR_SOURCE_DIR "/assets/commands/field_drive.csv");
  const ScriptedDriveResult r = RunScriptedDrive(robot, script, testing::DefaultPoseFilterOptions());
  ASSERT_TRUE(r.ok) << r.error;
  const Eigen::Vector2d end = r.final_true_X_WV.translation().head<2>();
  EXPECT_LT((end - world.course.goal_m).norm(), world.course.goal_tolerance_m)
      << "ended at " << end.transpose() << ", goal " << world.course.goal_m.transpose();
  EXPECT_EQ(r.bumper_hits, 0);
  EXPECT_GT(r.distance_m, 55.0);
  EXPECT_LT(r.max_position_error_m, 1.0);
}

}  // namespace
}  // namespace lagr::vehicle
