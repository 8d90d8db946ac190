// The vehicle's behaviour in minimal worlds: straight drive, turning in place,
// barrier, grass, brush, slopes (the vehicle's acceptance tests).
#include "vehicle/model/skid_steer_vehicle.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "tests/vehicle/vehicle_test_helpers.h"

namespace lagr::vehicle {
namespace {

using testing::VehicleRig;

double Yaw(const Eigen::Isometry3d& X) { return std::atan2(X.linear()(1, 0), X.linear()(0, 0)); }

TEST(SkidSteerVehicleTest, StraightDriveHoldsSpeedAndHeading) {
  VehicleRig rig(testing::FlatWorld(), testing::DefaultVehicleConfig(), -8.0);
  rig.Drive(1.0, 1.0, 3.0);  // accelerate and settle
  const Eigen::Isometry3d X0 = rig.vehicle().X_WV();
  const double t0 = rig.time_s();
  double distance = 0.0;
  Eigen::Vector3d last = X0.translation();
  rig.Drive(1.0, 1.0, 10.0, [&](const VehicleRig& r) {
    const Eigen::Vector3d p = r.vehicle().X_WV().translation();
    distance += (p - last).head<2>().norm();
    last = p;
  });
  const double speed = distance / (rig.time_s() - t0);
  const double drift_deg = std::abs(Yaw(rig.vehicle().X_WV()) - Yaw(X0)) * 180.0 / std::numbers::pi;
  EXPECT_NEAR(speed, 1.0, 0.05) << "mean speed over " << distance << " m";
  EXPECT_LT(drift_deg, 2.0) << "heading drift over " << distance << " m";
  EXPECT_GT(distance, 9.5);
}

TEST(SkidSteerVehicleTest, TurnsInPlace) {
  VehicleRig rig(testing::FlatWorld());
  const Eigen::Vector3d p0 = rig.vehicle().X_WV().translation();
  double turned = 0.0, last_yaw = 0.0, max_offset = 0.0;
  rig.Drive(-0.5, 0.5, 40.0, [&](const VehicleRig& r) {
    if (turned >= 2.0 * std::numbers::pi) return;
    const double yaw = Yaw(r.vehicle().X_WV());
    turned += std::remainder(yaw - last_yaw, 2.0 * std::numbers::pi);
    last_yaw = yaw;
    max_offset = std::max(max_offset, (r.vehicle().X_WV().translation() - p0).head<2>().norm());
  });
  EXPECT_GE(turned, 2.0 * std::numbers::pi) << "did not complete a full turn in 40 s";
  EXPECT_LT(max_offset, 0.2) << "footprint centre wandered while turning";
}

TEST(SkidSteerVehicleTest, BarrierTriggersBumperAndBlocks) {
  sim::World world = testing::FlatWorld();
  testing::AddBarrier(world, 3.0);
  VehicleRig rig(world);
  const double front = 0.5 * rig.vehicle().config().body.length_m;
  double contact_t = -1.0, bumper_t = -1.0, max_front_x = -1e9;
  rig.Drive(1.0, 1.0, 8.0, [&](const VehicleRig& r) {
    const double front_x = (r.vehicle().X_WV() * Eigen::Vector3d(front, 0, 0.2)).x();
    max_front_x = std::max(max_front_x, front_x);
    if (contact_t < 0 && r.vehicle().ComputeObstacleContact()) contact_t = r.time_s();
    if (bumper_t < 0 && r.vehicle().ComputeBumperContact()) bumper_t = r.time_s();
  });
  ASSERT_GT(contact_t, 0.0) << "never touched the barrier; front reached x = " << max_front_x;
  ASSERT_GT(bumper_t, 0.0) << "bumper never triggered";
  EXPECT_LT(bumper_t - contact_t, 0.1) << "contact at " << contact_t << " s, bumper at " << bumper_t << " s";
  EXPECT_LT(max_front_x, 3.0 - 0.025 + 0.03) << "bumper front passed into the 5 cm barrier at x = 3";
  EXPECT_LT(std::abs(rig.vehicle().forward_speed_mps()), 0.05) << "still moving against the barrier";
}

// Mean forward speed over x in [x0, x1], driving at 1 m/s from x = -6;
// counts the steps on which the bumper was pressed.
double MeanSpeedThrough(const sim::World& world, double x0, double x1, double* x_reached, int* bumper_steps) {
  VehicleRig rig(world, testing::DefaultVehicleConfig(), -6.0);
  double t_in = -1, t_out = -1, max_x = -1e9;
  *bumper_steps = 0;
  rig.Drive(1.0, 1.0, 25.0, [&](const VehicleRig& r) {
    *bumper_steps += r.vehicle().ComputeBumperContact() ? 1 : 0;
    const double x = r.vehicle().X_WV().translation().x();
    max_x = std::max(max_x, x);
    if (t_in < 0 && x >= x0) t_in = r.time_s();
    if (t_out < 0 && x >= x1) t_out = r.time_s();
  });
  *x_reached = max_x;
  if (t_in < 0 || t_out < 0) return 0.0;
  return (x1 - x0) / (t_out - t_in);
}

TEST(SkidSteerVehicleTest, PassableGrassSlowsButLetsThrough) {
  sim::World dirt = testing::FlatWorld();
  sim::World grass = testing::FlatWorld();
  testing::AddVegetation(grass, 0.0, 6.0, /*passable=*/true);
  double reached_dirt = 0, reached_grass = 0;
  int bumper_dirt = 0, bumper_grass = 0;
  const double v_dirt = MeanSpeedThrough(dirt, 1.0, 5.0, &reached_dirt, &bumper_dirt);
  const double v_grass = MeanSpeedThrough(grass, 1.0, 5.0, &reached_grass, &bumper_grass);
  EXPECT_GT(reached_grass, 8.0) << "stuck in passable grass";
  EXPECT_EQ(bumper_grass, 0) << "passable grass must never press the bumper";
  EXPECT_GT(v_grass, 0.3) << "dirt " << v_dirt << " m/s";
  EXPECT_LT(v_grass, 0.9 * v_dirt) << "grass " << v_grass << " m/s vs dirt " << v_dirt << " m/s";
}

TEST(SkidSteerVehicleTest, ImpassableBrushStopsIt) {
  sim::World world = testing::FlatWorld();
  testing::AddVegetation(world, 0.0, 4.0, /*passable=*/false);
  double reached = 0;
  int bumper_steps = 0;
  MeanSpeedThrough(world, 0.5, 4.0, &reached, &bumper_steps);
  EXPECT_LT(reached, 0.0 - 0.6 + 0.05) << "footprint centre got to x = " << reached << " (brush edge at 0)";
  EXPECT_GT(bumper_steps, 1000) << "brush presses the bumper while the vehicle pushes it";
}

// Highest point the V origin reaches driving up a ramp at full speed. Terrain
// must never press the bumper, even where the bumper meets the slope.
double HeightReachedOnRamp(double slope_deg) {
  sim::World world = testing::FlatWorld();
  testing::AddRamp(world, 0.0, slope_deg);
  VehicleRig rig(world, testing::DefaultVehicleConfig(), -4.0);
  double max_z = 0.0;
  int bumper_steps = 0;
  rig.Drive(1.3, 1.3, 25.0, [&](const VehicleRig& r) {
    max_z = std::max(max_z, r.vehicle().X_WV().translation().z());
    bumper_steps += r.vehicle().ComputeBumperContact() ? 1 : 0;
  });
  EXPECT_EQ(bumper_steps, 0) << "terrain pressed the bumper on the " << slope_deg << " deg ramp";
  return max_z;
}

TEST(SkidSteerVehicleTest, ClimbsFifteenDegreesNotThirtyFive) {
  const double top15 = 12.0 * std::tan(15.0 * std::numbers::pi / 180.0);
  const double z15 = HeightReachedOnRamp(15.0);
  const double z35 = HeightReachedOnRamp(35.0);
  EXPECT_GT(z15, top15 - 0.05) << "did not reach the top of the 15 deg ramp (" << top15 << " m)";
  EXPECT_LT(z35, 1.0) << "climbed the 35 deg ramp to " << z35 << " m";
}

// The largest |roll| of a vehicle set down facing east across a side slope of
// `slope_deg` (the ground rises north over the whole terrain), on ground of
// friction `mu`, while it drives slowly along the slope for 8 s (or until it
// has rolled over, before it tumbles off the terrain).
double MaxRollOnSideSlope(double slope_deg, double mu) {
  sim::World world = testing::FlatWorld(20.0);
  world.materials[0].friction = mu;
  const double slope_rad = slope_deg * std::numbers::pi / 180.0;
  sim::RampSpec r;
  r.start_m = Eigen::Vector2d(0.0, -19.0);
  r.heading_rad = 0.5 * std::numbers::pi;
  r.length_m = 38.0;
  r.width_m = 40.0;
  r.slope_rad = slope_rad;
  world.terrain.ramps.push_back(r);
  Eigen::Isometry3d X_WV = Eigen::Isometry3d::Identity();
  X_WV.linear() = Eigen::AngleAxisd(slope_rad, Eigen::Vector3d::UnitX()).toRotationMatrix();  // left side uphill
  X_WV.translation() = Eigen::Vector3d(-5.0, 0.0, 19.0 * std::tan(slope_rad) + 0.01);
  VehicleRig rig(world, testing::DefaultVehicleConfig(), X_WV);
  double max_roll = 0.0;
  for (int k = 0; k < 32 && max_roll < 0.5 * std::numbers::pi; ++k) {
    rig.Drive(0.3, 0.3, 0.25, [&](const VehicleRig& v) {
      const Eigen::Matrix3d R = v.vehicle().X_WV().linear();
      max_roll = std::max(max_roll, std::abs(std::atan2(R(2, 1), R(2, 2))));
    });
  }
  return max_roll * 180.0 / std::numbers::pi;
}

// Rollover where the geometry says: the static tipping angle of the default
// body is atan((track / 2) / cg height) = atan(0.3 / 0.35) = 40.6 deg, and the
// downhill suspension's compression rolls the body about 3.7 deg further than
// the slope (37.7 deg of roll on a 34 deg slope), so it goes over from about
// 37 deg of slope. On grippy ground (mu 3: lateral 1.35, no sideways slide
// before 53 deg) 33 deg leaves it upright and 42 deg, past even the static
// angle of the 0.7 m body width (45 deg of roll), rolls it over.
TEST(SkidSteerVehicleTest, RollsOverOnASideSlopePastTheTippingAngleOnly) {
  const double tipping_deg = std::atan(0.5 * testing::DefaultVehicleConfig().drive.track_width_m /
                                       testing::DefaultVehicleConfig().body.cg_height_m) *
                             180.0 / std::numbers::pi;
  EXPECT_NEAR(tipping_deg, 40.6, 0.05);
  const double roll33 = MaxRollOnSideSlope(33.0, 3.0);
  const double roll42 = MaxRollOnSideSlope(42.0, 3.0);
  EXPECT_GT(roll33, 33.0) << "not on the slope";
  EXPECT_LT(roll33, tipping_deg) << "went past the tipping angle on a 33 deg side slope";
  EXPECT_GT(roll42, 90.0) << "did not roll over on a 42 deg side slope (max roll " << roll42 << " deg)";
}

}  // namespace
}  // namespace lagr::vehicle
