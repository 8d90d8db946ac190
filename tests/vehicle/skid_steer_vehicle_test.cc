// The vehicle's behaviour in minimal worlds: straight drive, turning in place,
// barrier, grass, brush, slopes (the vehicle's acceptance tests).
#include "vehicle/model/skid_steer_vehicle.h"

#include <cmath>
#include <cstdio>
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

// Mean wheel force (motor torque / wheel radius, both sides) and the chassis's
// pitch beyond the slope while wholly on a ramp of `deg`, driving at 1 m/s.
struct GradeClimb {
  double force_n = 0.0, extra_pitch_rad = 0.0, speed_mps = 0.0;
};
GradeClimb ClimbRamp(double deg) {
  sim::World world = testing::FlatWorld();
  testing::AddRamp(world, 0.0, deg);
  VehicleRig rig(world, testing::DefaultVehicleConfig(), -4.0);
  const double r = rig.vehicle().config().drive.wheel_radius_m;
  GradeClimb g;
  int n = 0;
  rig.Drive(1.0, 1.0, 16.0, [&](const VehicleRig& v) {
    const double x = v.vehicle().X_WV().translation().x();
    if (x < 3.0 || x > 8.0) return;
    g.force_n += (v.vehicle().side(SkidSteerVehicle::kLeft).torque_nm +
                  v.vehicle().side(SkidSteerVehicle::kRight).torque_nm) / r;
    const Eigen::Matrix3d R = v.vehicle().X_WV().linear();
    g.extra_pitch_rad += std::asin(R(2, 0)) - deg * std::numbers::pi / 180.0;  // nose-up pitch beyond the slope
    g.speed_mps += v.vehicle().forward_speed_mps();
    ++n;
  });
  EXPECT_GT(n, 100) << "never drove the middle of the " << deg << " deg ramp";
  if (n > 0) {
    g.force_n /= n;
    g.extra_pitch_rad /= n;
    g.speed_mps /= n;
  }
  return g;
}

// The pull of a grade against what the motors give (docs/vehicle.md). The
// slope's own pull is m g sin: 305 N on 15 deg, plus crr m g cos = 23 N of
// rolling resistance, of the 2 x 60 N m / 0.2 m = 600 N the motors give. The
// model needs more: its ray-cast suspension pushes along the chassis z axis,
// and the load transfer to the rear wheels (F h / wheelbase) pitches the
// chassis nose-up past the slope by atan(transfer / stiffness / wheelbase),
// about 3 deg on 15 deg, so the weight-carrying forces lean back and pull
// m g cos sin(extra pitch) downhill too: 387 N in all on 15 deg, which this
// test predicts from the measured pitch; the climbing limit is about 25 deg,
// not the 29.5 deg the motors alone would give; and at rest the vehicle creeps
// downhill faster than the slope alone would make it.
TEST(SkidSteerVehicleTest, GradeForcesAreWhatTheDocsState) {
  const VehicleConfig c = testing::DefaultVehicleConfig();
  const double g = 9.81, crr = testing::FlatWorld().materials[0].rolling_resistance;
  const double r = c.drive.wheel_radius_m, w = c.body.mass_kg * g;
  const double motors_n = 2.0 * c.drive.max_torque_nm / r;
  EXPECT_NEAR(motors_n, 600.0, 1e-9);
  EXPECT_NEAR(w * std::sin(15.0 * std::numbers::pi / 180.0), 305.0, 1.0);
  EXPECT_NEAR(w * std::sin(35.0 * std::numbers::pi / 180.0), 675.0, 1.0);
  for (const double deg : {10.0, 15.0, 20.0}) {
    const double a = deg * std::numbers::pi / 180.0;
    const GradeClimb climb = ClimbRamp(deg);
    const double slope_n = w * (std::sin(a) + crr * std::cos(a));
    const double predicted = slope_n + w * std::cos(a) * std::sin(climb.extra_pitch_rad);
    // The extra pitch from the load transfer of the measured force.
    const double transfer_n = climb.force_n * c.body.cg_height_m / c.drive.wheelbase_m;
    const double pitch_predicted =
        std::atan(transfer_n / c.drive.suspension_stiffness_npm / c.drive.wheelbase_m);
    std::printf("%.0f deg: wheel force %.1f N = slope and rolling %.1f N + lean-back %.1f N (predicted %.1f N); "
                "extra pitch %.2f deg (load transfer predicts %.2f deg); speed %.3f m/s\n",
                deg, climb.force_n, slope_n, predicted - slope_n, predicted, climb.extra_pitch_rad * 180 / std::numbers::pi,
                pitch_predicted * 180 / std::numbers::pi, climb.speed_mps);
    EXPECT_NEAR(climb.force_n, predicted, 0.03 * predicted) << deg << " deg";
    EXPECT_NEAR(climb.extra_pitch_rad, pitch_predicted, 0.2 * pitch_predicted) << deg << " deg";
    if (deg == 15.0) {
      EXPECT_NEAR(climb.force_n, 387.0, 10.0) << "docs/vehicle.md: 387 N on 15 deg";
    }
  }
  // The limit: 24 deg is climbed from the flat; set down on 26 deg, the motors
  // at their torque limit, it slides back.
  EXPECT_GT(HeightReachedOnRamp(24.0), 12.0 * std::tan(24.0 * std::numbers::pi / 180.0) - 0.05);
  {
    sim::World world = testing::FlatWorld();
    testing::AddRamp(world, 0.0, 26.0);
    const double a = 26.0 * std::numbers::pi / 180.0;
    Eigen::Isometry3d X_WV = Eigen::Isometry3d::Identity();
    X_WV.linear() = Eigen::AngleAxisd(-a, Eigen::Vector3d::UnitY()).toRotationMatrix();  // nose up the slope
    X_WV.translation() = Eigen::Vector3d(6.0, 0.0, 6.0 * std::tan(a) + 0.01);
    VehicleRig rig(world, c, X_WV);
    int saturated = 0, steps = 0;
    rig.Drive(1.3, 1.3, 6.0, [&](const VehicleRig& v) {
      ++steps;
      saturated += std::min(v.vehicle().side(SkidSteerVehicle::kLeft).torque_nm,
                            v.vehicle().side(SkidSteerVehicle::kRight).torque_nm) >= 0.999 * c.drive.max_torque_nm;
    });
    const double x = rig.vehicle().X_WV().translation().x();
    std::printf("26 deg, full command: from x = 6.00 to %.2f m in 6 s, torque-limited on %d of %d steps\n", x,
                saturated, steps);
    EXPECT_LT(x, 6.0) << "climbed 26 deg";
    EXPECT_GT(saturated, steps * 9 / 10);
  }
  // At rest on 15 deg, no command: the proportional controller (no brake)
  // gives way to the pull, (305 - 23 + lean-back) N / (2 x 150 N m/(m/s) /
  // 0.2 m), about 0.22 m/s, plus the tyres' slip: 0.25 m/s.
  {
    sim::World world = testing::FlatWorld();
    testing::AddRamp(world, 0.0, 15.0);
    const double a = 15.0 * std::numbers::pi / 180.0;
    Eigen::Isometry3d X_WV = Eigen::Isometry3d::Identity();
    X_WV.linear() = Eigen::AngleAxisd(-a, Eigen::Vector3d::UnitY()).toRotationMatrix();
    X_WV.translation() = Eigen::Vector3d(6.0, 0.0, 6.0 * std::tan(a) + 0.01);
    VehicleRig rig(world, c, X_WV);
    rig.Drive(0.0, 0.0, 3.0);
    double speed_sum = 0.0, pitch_sum = 0.0;
    int n = 0;
    rig.Drive(0.0, 0.0, 2.0, [&](const VehicleRig& v) {
      speed_sum += v.vehicle().forward_speed_mps();
      pitch_sum += std::asin(v.vehicle().X_WV().linear()(2, 0)) - a;
      ++n;
    });
    const double creep = -speed_sum / n, extra_pitch = pitch_sum / n;
    const double pull_n = w * (std::sin(a) - crr * std::cos(a) + std::cos(a) * std::sin(extra_pitch));
    const double predicted = pull_n / (2.0 * c.drive.motor_speed_gain / r);
    std::printf("15 deg at rest: creeps downhill at %.3f m/s (pull %.1f N with %.2f deg of extra pitch; the "
                "controller alone gives %.3f m/s)\n",
                creep, pull_n, extra_pitch * 180 / std::numbers::pi, predicted);
    EXPECT_GT(creep, predicted);
    EXPECT_LT(creep, predicted + 0.04) << "the controller's give plus the tyres' slip";
    EXPECT_NEAR(creep, 0.25, 0.02) << "docs/vehicle.md: 0.25 m/s on 15 deg";
  }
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

// Rollover where the geometry says. The static tipping angle of the default
// body is atan((track / 2) / cg height) = atan(0.3 / 0.35) = 40.6 deg (the
// track is that of the wheels' contact points, drive.track_width_m 0.6 m; the
// 0.7 m body width is the chassis box, which does not touch the ground). But the
// suspension is soft: near tipping the whole weight normal to the slope rests
// on the downhill wheels, which compress by m g cos(slope) / (wheels per side x
// stiffness) = 39 mm more than the unloaded uphill ones, rolling the body
// atan(39 mm / 0.6 m) = 3.7 deg further than the slope; so it tips from a slope
// of about 40.6 - 3.7 = 36.9 deg. On grippy ground (mu 3: lateral 1.35, no
// sideways slide before 53 deg) 2.5 deg below that it stays upright, 2 deg
// above it (still below the static 40.6 deg) it rolls over, and so it does at
// 42 deg, past even the static angle of the 0.7 m body width (45 deg of roll).
TEST(SkidSteerVehicleTest, RollsOverOnASideSlopePastTheTippingAngleOnly) {
  const VehicleConfig c = testing::DefaultVehicleConfig();
  const double deg = 180.0 / std::numbers::pi;
  const double static_rad = std::atan(0.5 * c.drive.track_width_m / c.body.cg_height_m);
  EXPECT_NEAR(static_rad * deg, 40.6, 0.05);
  double tip_rad = static_rad;
  for (int k = 0; k < 20; ++k) {
    const double compression_m =
        c.body.mass_kg * 9.81 * std::cos(tip_rad) / (c.drive.wheels_per_side * c.drive.suspension_stiffness_npm);
    tip_rad = static_rad - std::atan(compression_m / c.drive.track_width_m);
  }
  const double tip_deg = tip_rad * deg;
  EXPECT_NEAR(tip_deg, 36.9, 0.2);
  const double below = tip_deg - 2.5, above = tip_deg + 2.0;
  const double roll_below = MaxRollOnSideSlope(below, 3.0);
  const double roll_above = MaxRollOnSideSlope(above, 3.0);
  const double roll42 = MaxRollOnSideSlope(42.0, 3.0);
  std::printf("tipping: static %.1f deg, with the suspension %.1f deg; max roll on %.1f deg %.1f, on %.1f deg %.1f, "
              "on 42 deg %.1f\n",
              static_rad * deg, tip_deg, below, roll_below, above, roll_above, roll42);
  EXPECT_GT(roll_below, below) << "not on the slope";
  EXPECT_LT(roll_below, static_rad * deg) << "went past the tipping angle on a " << below << " deg side slope";
  EXPECT_GT(roll_above, 90.0) << "did not roll over on a " << above << " deg side slope";
  EXPECT_GT(roll42, 90.0) << "did not roll over on a 42 deg side slope";
}

}  // namespace
}  // namespace lagr::vehicle
