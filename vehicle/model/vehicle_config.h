// VehicleConfig: the `body` and `drive` sections of vehicle/lagr.yaml, the
// parameters of the simulated skid-steer LAGR vehicle (skid_steer_vehicle.h).
// docs/vehicle.md documents every key with its unit, default and range; the
// defaults are close to the LAGR robot (about 120 kg, 1.2 m x 0.7 m, 0.2 m
// wheels, 1.3 m/s).
#pragma once

#include <string>

#include "tools/common/yaml_map.h"

namespace lagr::vehicle {

struct BodyConfig {
  double mass_kg = 120.0;
  double length_m = 1.2;            // footprint, bumper face to rear
  double width_m = 0.7;
  double height_m = 0.6;            // top of the chassis box above ground
  double ground_clearance_m = 0.15; // bottom of the chassis box above ground
  double bumper_height_m = 0.25;    // top of the front contact bumper above ground
  double bumper_depth_m = 0.05;     // how far the bumper stands out of the chassis front
  double cg_height_m = 0.35;        // centre of mass above ground
};

struct DriveConfig {
  double wheel_radius_m = 0.2;
  double track_width_m = 0.6;       // between left and right wheel centres
  double wheelbase_m = 0.45;        // between front and rear axles
  int wheels_per_side = 2;          // contact points per side, spread over the wheelbase
  double max_speed_mps = 1.3;       // wheel-speed commands are clamped to this
  double max_torque_nm = 60.0;      // per side, at the wheels
  double motor_torque_constant_nm_per_a = 2.0;
  double no_load_current_a = 0.5;   // per side, while the wheels turn
  double motor_speed_gain = 150.0;   // N*m per (m/s) of wheel-speed error, before the limit
  double drivetrain_inertia_kgm2 = 0.4;  // per side, reflected to the wheel axle
  double suspension_stiffness_npm = 12000.0;  // per wheel
  double suspension_damping_nspm = 800.0;     // per wheel
  double suspension_travel_m = 0.08;          // up and down from rest
  double slip_velocity_mps = 0.05;  // tyre friction reaches its limit at this slip speed
  double lateral_friction_scale = 0.45;  // lateral / longitudinal friction of the tyres
};

struct VehicleConfig {
  BodyConfig body;
  DriveConfig drive;

  // Throws ConfigError naming the field and value ("body.mass_kg (0) must be positive").
  void Validate() const;

  // Decodes `body` and `drive` from the root mapping of a lagr.yaml-like file
  // (other sections are left for their own modules), then validates.
  static VehicleConfig FromYaml(YamlMap& root);
  static VehicleConfig LoadFile(const std::string& path);
};

}  // namespace lagr::vehicle
