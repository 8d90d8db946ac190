// RobotDescription: the robot's geometry, one description that the simulated
// vehicle (vehicle/model) and the onboard software (perception, planner,
// vehicle/onboard) both read from the same keys of vehicle/lagr.yaml:
//
//   body        footprint (length_m x width_m, centred on V's origin, the
//               bumper face at x = length_m / 2), chassis box, bumper
//   drive       wheel radius, track, wheelbase (the front wheels touch the
//               ground at x = wheelbase_m / 2), top speed
//   sensors.ir  the two IR rangers: mount height, lateral offset, outward
//               angle, range limit
//
// Each piece is a Part() of its section: the simulator's config of that section
// (vehicle/model/vehicle_config.h, sensor_config.h) includes it and owns the
// section, adding what only the simulation models (mass, motors, noise).
// The camera rig is not here: each stereo frame carries its pair's model.
//
// The simulator builds the true robot from it; the onboard software drives the
// robot it believes in: the same description with the `calibration` section's
// errors added (RobotCalibration; all 0 by default: it knows the robot exactly).
#pragma once

#include <string>

#include <Eigen/Core>

#include "tools/common/settings.h"

namespace lagr {

struct RobotBody {
  double length_m = 1.2;             // footprint, bumper face to rear
  double width_m = 0.7;              // footprint
  double height_m = 0.6;             // top of the chassis box above ground
  double ground_clearance_m = 0.15;  // bottom of the chassis box above ground
  double bumper_height_m = 0.25;     // top of the front contact bumper above ground
  double bumper_depth_m = 0.05;      // how far the bumper plate stands out of the chassis front

  // x of the bumper face in V.
  double front_x_m() const { return 0.5 * length_m; }
  static const Settings<RobotBody>& Declaration();
};

struct RobotDrive {
  double wheel_radius_m = 0.2;
  double track_width_m = 0.6;   // between left and right wheel centres
  double wheelbase_m = 0.45;    // between front and rear axles (shorter than the track, so it pivots)
  double max_speed_mps = 1.3;   // the LAGR robot's top speed: wheel-speed commands are clamped to it

  // x in V where the front wheels touch the ground.
  double front_wheel_contact_x_m() const { return 0.5 * wheelbase_m; }
  static const Settings<RobotDrive>& Declaration();
};

// One IR ranger: where its ray starts in V and where it points.
struct IrMount {
  Eigen::Vector3d position_V = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction_V = Eigen::Vector3d::UnitX();  // unit, horizontal
  double yaw_rad = 0.0;  // of direction_V from V's x axis, + to the left
};

// The two forward IR rangers, mirror images of each other on the bumper face.
struct IrRangerMounts {
  double max_range_m = 1.0;
  double mount_height_m = 0.3;      // above ground, at the front of the chassis
  double lateral_offset_m = 0.2;    // left sensor at +y, right at -y
  double outward_angle_deg = 10.0;  // each sensor turned outward from straight ahead

  static const Settings<IrRangerMounts>& Declaration();
};

// The left (side = +1) or right (side = -1) IR ranger of a body: on the bumper
// face, its window kIrWindowAhead_m proud of it so a ray never starts inside the chassis.
inline constexpr double kIrWindowAhead_m = 0.005;
IrMount IrMountOf(const RobotBody& body, const IrRangerMounts& ir, double side);

struct RobotDescription {
  RobotBody body;
  RobotDrive drive;
  IrRangerMounts ir;

  // The left (side = +1) or right (side = -1) IR ranger.
  IrMount Ir(double side) const { return IrMountOf(body, ir, side); }

  void Validate() const;  // throws ConfigError naming the key and value
  // Reads body, drive and sensors.ir of a vehicle file's root mapping (their
  // other keys are the simulator's), then validates.
  static RobotDescription FromYaml(YamlMap& root);
  static RobotDescription LoadFile(const std::string& path);
  static const Settings<RobotDescription>& Declaration();
};

// The `calibration` section of a vehicle file: where the onboard software's
// belief about the robot differs from the truth (belief minus truth).
struct RobotCalibration {
  double ir_lateral_offset_m = 0.0;   // each IR ranger believed this much farther out
  double ir_outward_angle_deg = 0.0;  // and turned this much farther outward

  // The robot the onboard software believes in.
  RobotDescription Believed(const RobotDescription& truth) const;
  static RobotCalibration FromYaml(YamlMap& root);
  static const Settings<RobotCalibration>& Declaration();
};

// The rules between body and drive, shared with the simulator's config of the
// same sections: the drive fits under the body.
void CheckDriveFitsBody(const RobotBody& body, const RobotDrive& drive, const SettingsRules& rules);

}  // namespace lagr
