#include "vehicle/model/vehicle_config.h"

#include "vehicle/interface/vehicle_file.h"

namespace lagr::vehicle {

const Settings<BodyConfig>& BodyConfig::Declaration() {
  static const Settings<BodyConfig> s = [] {
    Settings<BodyConfig> s("body", "the chassis: one rigid box with a bumper plate in front");
    s.Field("mass_kg", &BodyConfig::mass_kg, Range::LeftOpen(0, 2000), "kg", "total mass");
    s.Include(RobotBody::Declaration());
    s.Field("cg_height_m", &BodyConfig::cg_height_m, Range::LeftOpen(0, 3), "m", "centre of mass above ground");
    return s;
  }();
  return s;
}

const Settings<DriveConfig>& DriveConfig::Declaration() {
  static const Settings<DriveConfig> s = [] {
    Settings<DriveConfig> s("drive", "wheels, motors and suspension");
    s.Include(RobotDrive::Declaration());
    s.Field("wheels_per_side", &DriveConfig::wheels_per_side, Range::Closed(1, 4), "",
            "ray-cast contact points per side");
    s.Field("max_torque_nm", &DriveConfig::max_torque_nm, Range::LeftOpen(0, 1000), "N·m",
            "motor torque limit per side, at the wheels");
    s.Field("motor_torque_constant_nm_per_a", &DriveConfig::motor_torque_constant_nm_per_a, Range::LeftOpen(0, 100),
            "N·m/A", "current = torque / this");
    s.Field("no_load_current_a", &DriveConfig::no_load_current_a, Range::Closed(0, 100), "A",
            "added current while a side's wheels turn");
    s.Field("motor_speed_gain", &DriveConfig::motor_speed_gain, Range::LeftOpen(0, 10000), "N·m/(m/s)",
            "speed controller gain before the torque limit");
    s.Field("drivetrain_inertia_kgm2", &DriveConfig::drivetrain_inertia_kgm2, Range::LeftOpen(0, 100), "kg·m²",
            "per side, reflected to the wheel axle");
    s.Field("suspension_stiffness_npm", &DriveConfig::suspension_stiffness_npm, Range::LeftOpen(0, 1e6), "N/m",
            "per contact point");
    s.Field("suspension_damping_nspm", &DriveConfig::suspension_damping_nspm, Range::Closed(0, 1e5), "N·s/m",
            "per contact point");
    s.Field("suspension_travel_m", &DriveConfig::suspension_travel_m, Range::LeftOpen(0, 0.5), "m",
            "up and down from rest; a stiff bump stop beyond");
    s.Field("slip_velocity_mps", &DriveConfig::slip_velocity_mps, Range::LeftOpen(0, 1), "m/s",
            "tyre friction reaches mu N at this slip speed");
    s.Field("lateral_friction_scale", &DriveConfig::lateral_friction_scale, Range::LeftOpen(0, 5), "",
            "sideways / lengthwise tyre friction (lugged tyres scrub)");
    return s;
  }();
  return s;
}

const Settings<VehicleConfig>& VehicleConfig::Declaration() {
  static const Settings<VehicleConfig> s = [] {
    Settings<VehicleConfig> s("", "the simulated vehicle's body and drive");
    s.Part("vehicle");
    s.Section(&VehicleConfig::body);
    s.Section(&VehicleConfig::drive);
    s.Rules([](const VehicleConfig& c, const SettingsRules& r) {
      CheckDriveFitsBody(c.body, c.drive, r);
      r.Require(c.drive.wheel_radius_m > c.body.ground_clearance_m - c.drive.suspension_travel_m,
                fmt::format("drive.wheel_radius_m ({}) must exceed body.ground_clearance_m - "
                            "drive.suspension_travel_m ({})",
                            c.drive.wheel_radius_m, c.body.ground_clearance_m - c.drive.suspension_travel_m));
    });
    return s;
  }();
  return s;
}

void VehicleConfig::Validate() const { Declaration().Validate(*this); }

VehicleConfig VehicleConfig::FromYaml(YamlMap& root) { return Declaration().FromParent(root); }

VehicleConfig VehicleConfig::LoadFile(const std::string& path) {
  YamlMap root = VehicleFile().Load(path);
  return FromYaml(root);
}

}  // namespace lagr::vehicle
