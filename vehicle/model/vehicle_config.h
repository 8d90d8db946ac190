// VehicleConfig: the `body` and `drive` sections of vehicle/lagr.yaml, the
// parameters of the simulated skid-steer LAGR vehicle (skid_steer_vehicle.h).
// Each section is the robot's geometry (vehicle/interface/robot_description.h,
// which the onboard software reads from the same keys) plus what only the
// simulation models. docs/vehicle.md lists every key with its unit, default and
// range; the defaults are close to the LAGR robot (about 120 kg, 1.2 m x 0.7 m,
// 0.2 m wheels, 1.3 m/s).
#pragma once

#include <string>

#include "tools/common/settings.h"
#include "vehicle/interface/robot_description.h"

namespace lagr::vehicle {

struct BodyConfig : RobotBody {
  double mass_kg = 120.0;
  double cg_height_m = 0.35;  // centre of mass above ground

  static const Settings<BodyConfig>& Declaration();
};

struct DriveConfig : RobotDrive {
  int wheels_per_side = 2;          // contact points per side, spread over the wheelbase
  double max_torque_nm = 60.0;      // per side, at the wheels
  double motor_torque_constant_nm_per_a = 2.0;
  double no_load_current_a = 0.5;   // per side, while the wheels turn
  double motor_speed_gain = 150.0;  // N*m per (m/s) of wheel-speed error, before the limit
  double drivetrain_inertia_kgm2 = 0.4;       // per side, reflected to the wheel axle
  double suspension_stiffness_npm = 12000.0;  // per wheel
  double suspension_damping_nspm = 800.0;     // per wheel
  double suspension_travel_m = 0.08;          // up and down from rest
  double slip_velocity_mps = 0.05;       // tyre friction reaches its limit at this slip speed
  double lateral_friction_scale = 0.45;  // lateral / longitudinal friction of the tyres

  static const Settings<DriveConfig>& Declaration();
};

struct VehicleConfig {
  BodyConfig body;
  DriveConfig drive;

  // Throws ConfigError naming the key and value ("body.mass_kg: 0 is out of range: ...").
  void Validate() const;
  // Decodes `body` and `drive` from the root mapping of a vehicle file (other
  // sections are left for their own modules), then validates.
  static VehicleConfig FromYaml(YamlMap& root);
  static VehicleConfig LoadFile(const std::string& path);
  static const Settings<VehicleConfig>& Declaration();
};

}  // namespace lagr::vehicle
