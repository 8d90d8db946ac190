#include "vehicle/model/vehicle_config.h"

#include <fmt/format.h>

#include "tools/common/config_error.h"

namespace lagr::vehicle {
namespace {

void RequirePositive(const char* name, double v) {
  if (!(v > 0.0)) throw ConfigError(fmt::format("{} ({}) must be positive", name, v));
}

}  // namespace

void VehicleConfig::Validate() const {
  RequirePositive("body.mass_kg", body.mass_kg);
  RequirePositive("body.length_m", body.length_m);
  RequirePositive("body.width_m", body.width_m);
  RequirePositive("body.height_m", body.height_m);
  RequirePositive("body.ground_clearance_m", body.ground_clearance_m);
  RequirePositive("body.bumper_depth_m", body.bumper_depth_m);
  RequirePositive("body.cg_height_m", body.cg_height_m);
  if (body.ground_clearance_m >= body.height_m) {
    throw ConfigError(fmt::format("body.ground_clearance_m ({}) must be below body.height_m ({})",
                                  body.ground_clearance_m, body.height_m));
  }
  if (body.bumper_height_m <= body.ground_clearance_m || body.bumper_height_m > body.height_m) {
    throw ConfigError(fmt::format("body.bumper_height_m ({}) must be in (ground_clearance_m, height_m] = ({}, {}]",
                                  body.bumper_height_m, body.ground_clearance_m, body.height_m));
  }
  if (body.bumper_depth_m >= 0.5 * body.length_m) {
    throw ConfigError(fmt::format("body.bumper_depth_m ({}) must be less than half of body.length_m ({})",
                                  body.bumper_depth_m, body.length_m));
  }
  RequirePositive("drive.wheel_radius_m", drive.wheel_radius_m);
  RequirePositive("drive.track_width_m", drive.track_width_m);
  RequirePositive("drive.wheelbase_m", drive.wheelbase_m);
  if (drive.track_width_m > body.width_m) {
    throw ConfigError(fmt::format("drive.track_width_m ({}) must not exceed body.width_m ({})", drive.track_width_m,
                                  body.width_m));
  }
  if (drive.wheelbase_m > body.length_m) {
    throw ConfigError(fmt::format("drive.wheelbase_m ({}) must not exceed body.length_m ({})", drive.wheelbase_m,
                                  body.length_m));
  }
  if (drive.wheel_radius_m <= body.ground_clearance_m - drive.suspension_travel_m) {
    throw ConfigError(fmt::format(
        "drive.wheel_radius_m ({}) must exceed body.ground_clearance_m - drive.suspension_travel_m ({})",
        drive.wheel_radius_m, body.ground_clearance_m - drive.suspension_travel_m));
  }
  if (drive.wheels_per_side < 1 || drive.wheels_per_side > 4) {
    throw ConfigError(fmt::format("drive.wheels_per_side ({}) must be in [1, 4]", drive.wheels_per_side));
  }
  RequirePositive("drive.max_speed_mps", drive.max_speed_mps);
  RequirePositive("drive.max_torque_nm", drive.max_torque_nm);
  RequirePositive("drive.motor_torque_constant_nm_per_a", drive.motor_torque_constant_nm_per_a);
  if (drive.no_load_current_a < 0) {
    throw ConfigError(fmt::format("drive.no_load_current_a ({}) must be >= 0", drive.no_load_current_a));
  }
  RequirePositive("drive.motor_speed_gain", drive.motor_speed_gain);
  RequirePositive("drive.drivetrain_inertia_kgm2", drive.drivetrain_inertia_kgm2);
  RequirePositive("drive.suspension_stiffness_npm", drive.suspension_stiffness_npm);
  if (drive.suspension_damping_nspm < 0) {
    throw ConfigError(fmt::format("drive.suspension_damping_nspm ({}) must be >= 0", drive.suspension_damping_nspm));
  }
  RequirePositive("drive.suspension_travel_m", drive.suspension_travel_m);
  RequirePositive("drive.slip_velocity_mps", drive.slip_velocity_mps);
  RequirePositive("drive.lateral_friction_scale", drive.lateral_friction_scale);
}

VehicleConfig VehicleConfig::FromYaml(YamlMap& root) {
  VehicleConfig c;
  if (auto m = root.GetMap("body")) {
    BodyConfig& b = c.body;
    b.mass_kg = m->Get("mass_kg", b.mass_kg, Range::LeftOpen(0, 2000));
    b.length_m = m->Get("length_m", b.length_m, Range::LeftOpen(0, 5));
    b.width_m = m->Get("width_m", b.width_m, Range::LeftOpen(0, 5));
    b.height_m = m->Get("height_m", b.height_m, Range::LeftOpen(0, 3));
    b.ground_clearance_m = m->Get("ground_clearance_m", b.ground_clearance_m, Range::LeftOpen(0, 1));
    b.bumper_height_m = m->Get("bumper_height_m", b.bumper_height_m, Range::LeftOpen(0, 3));
    b.bumper_depth_m = m->Get("bumper_depth_m", b.bumper_depth_m, Range::LeftOpen(0, 0.5));
    b.cg_height_m = m->Get("cg_height_m", b.cg_height_m, Range::LeftOpen(0, 3));
    m->Finish();
  }
  if (auto m = root.GetMap("drive")) {
    DriveConfig& d = c.drive;
    d.wheel_radius_m = m->Get("wheel_radius_m", d.wheel_radius_m, Range::LeftOpen(0, 1));
    d.track_width_m = m->Get("track_width_m", d.track_width_m, Range::LeftOpen(0, 5));
    d.wheelbase_m = m->Get("wheelbase_m", d.wheelbase_m, Range::LeftOpen(0, 5));
    d.wheels_per_side = m->GetInt("wheels_per_side", d.wheels_per_side, Range::Closed(1, 4));
    d.max_speed_mps = m->Get("max_speed_mps", d.max_speed_mps, Range::LeftOpen(0, 10));
    d.max_torque_nm = m->Get("max_torque_nm", d.max_torque_nm, Range::LeftOpen(0, 1000));
    d.motor_torque_constant_nm_per_a =
        m->Get("motor_torque_constant_nm_per_a", d.motor_torque_constant_nm_per_a, Range::LeftOpen(0, 100));
    d.no_load_current_a = m->Get("no_load_current_a", d.no_load_current_a, Range::Closed(0, 100));
    d.motor_speed_gain = m->Get("motor_speed_gain", d.motor_speed_gain, Range::LeftOpen(0, 10000));
    d.drivetrain_inertia_kgm2 = m->Get("drivetrain_inertia_kgm2", d.drivetrain_inertia_kgm2, Range::LeftOpen(0, 100));
    d.suspension_stiffness_npm =
        m->Get("suspension_stiffness_npm", d.suspension_stiffness_npm, Range::LeftOpen(0, 1e6));
    d.suspension_damping_nspm = m->Get("suspension_damping_nspm", d.suspension_damping_nspm, Range::Closed(0, 1e5));
    d.suspension_travel_m = m->Get("suspension_travel_m", d.suspension_travel_m, Range::LeftOpen(0, 0.5));
    d.slip_velocity_mps = m->Get("slip_velocity_mps", d.slip_velocity_mps, Range::LeftOpen(0, 1));
    d.lateral_friction_scale = m->Get("lateral_friction_scale", d.lateral_friction_scale, Range::LeftOpen(0, 5));
    m->Finish();
  }
  try {
    c.Validate();
  } catch (const ConfigError& e) {
    throw ConfigError(fmt::format("{}: {}", root.file(), e.what()));
  }
  return c;
}

VehicleConfig VehicleConfig::LoadFile(const std::string& path) {
  YamlMap root = YamlMap::LoadFile(path);
  return FromYaml(root);
}

}  // namespace lagr::vehicle
