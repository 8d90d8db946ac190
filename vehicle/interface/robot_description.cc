#include "vehicle/interface/robot_description.h"

#include <cmath>
#include <numbers>

#include "vehicle/interface/vehicle_file.h"

namespace lagr {

const Settings<RobotBody>& RobotBody::Declaration() {
  static const Settings<RobotBody> s = [] {
    Settings<RobotBody> s("body", "the robot's body: footprint, chassis box, bumper");
    s.Part("robot");
    s.Field("length_m", &RobotBody::length_m, Range::LeftOpen(0, 5), "m", "footprint length, bumper face to rear");
    s.Field("width_m", &RobotBody::width_m, Range::LeftOpen(0, 5), "m", "footprint width");
    s.Field("height_m", &RobotBody::height_m, Range::LeftOpen(0, 3), "m", "top of the chassis box above ground");
    s.Field("ground_clearance_m", &RobotBody::ground_clearance_m, Range::LeftOpen(0, 1), "m",
            "bottom of the chassis box above ground; below `height_m`");
    s.Field("bumper_height_m", &RobotBody::bumper_height_m, Range::LeftOpen(0, 3), "m",
            "top of the contact bumper above ground; above `ground_clearance_m`, at most `height_m`");
    s.Field("bumper_depth_m", &RobotBody::bumper_depth_m, Range::LeftOpen(0, 0.5), "m",
            "how far the bumper plate stands out of the chassis front; under `length_m` / 2");
    s.Rules([](const RobotBody& b, const SettingsRules& r) {
      r.Require(b.ground_clearance_m < b.height_m,
                fmt::format("ground_clearance_m ({}) must be below height_m ({})", b.ground_clearance_m, b.height_m));
      r.Require(b.bumper_height_m > b.ground_clearance_m && b.bumper_height_m <= b.height_m,
                fmt::format("bumper_height_m ({}) must be in (ground_clearance_m, height_m] = ({}, {}]",
                            b.bumper_height_m, b.ground_clearance_m, b.height_m));
      r.Require(b.bumper_depth_m < 0.5 * b.length_m,
                fmt::format("bumper_depth_m ({}) must be less than half of length_m ({})", b.bumper_depth_m,
                            b.length_m));
    });
    return s;
  }();
  return s;
}

const Settings<RobotDrive>& RobotDrive::Declaration() {
  static const Settings<RobotDrive> s = [] {
    Settings<RobotDrive> s("drive", "the robot's wheels");
    s.Part("robot");
    s.Field("wheel_radius_m", &RobotDrive::wheel_radius_m, Range::LeftOpen(0, 1), "m",
            "wheel radius (encoders and tyre slip use it)");
    s.Field("track_width_m", &RobotDrive::track_width_m, Range::LeftOpen(0, 5), "m",
            "between left and right contact points; at most `body.width_m`");
    s.Field("wheelbase_m", &RobotDrive::wheelbase_m, Range::LeftOpen(0, 5), "m",
            "span of each side's contact points, at most `body.length_m`; shorter than the track so that it pivots; "
            "the front wheels touch the ground at half of it");
    s.Field("max_speed_mps", &RobotDrive::max_speed_mps, Range::LeftOpen(0, 10), "m/s",
            "the robot's top speed: wheel-speed commands are clamped to ± this");
    return s;
  }();
  return s;
}

const Settings<IrRangerMounts>& IrRangerMounts::Declaration() {
  static const Settings<IrRangerMounts> s = [] {
    Settings<IrRangerMounts> s("sensors.ir", "the two forward IR rangers");
    s.Part("robot");
    s.Field("max_range_m", &IrRangerMounts::max_range_m, Range::LeftOpen(0, 10), "m", "range limit");
    s.Field("mount_height_m", &IrRangerMounts::mount_height_m, Range::LeftOpen(0, 2), "m", "above ground");
    s.Field("lateral_offset_m", &IrRangerMounts::lateral_offset_m, Range::Closed(0, 2), "m",
            "left at +y, right at −y");
    s.Field("outward_angle_deg", &IrRangerMounts::outward_angle_deg, Range::Closed(-90, 90), "deg",
            "each turned away from straight ahead");
    return s;
  }();
  return s;
}

void CheckDriveFitsBody(const RobotBody& body, const RobotDrive& drive, const SettingsRules& r) {
  r.Require(drive.track_width_m <= body.width_m,
            fmt::format("drive.track_width_m ({}) must not exceed body.width_m ({})", drive.track_width_m,
                        body.width_m));
  r.Require(drive.wheelbase_m <= body.length_m,
            fmt::format("drive.wheelbase_m ({}) must not exceed body.length_m ({})", drive.wheelbase_m,
                        body.length_m));
}

const Settings<RobotDescription>& RobotDescription::Declaration() {
  static const Settings<RobotDescription> s = [] {
    Settings<RobotDescription> s("", "the robot's geometry");
    s.Part("robot");
    s.Section(&RobotDescription::body);
    s.Section(&RobotDescription::drive);
    s.Section(&RobotDescription::ir);
    s.Rules([](const RobotDescription& d, const SettingsRules& r) { CheckDriveFitsBody(d.body, d.drive, r); });
    return s;
  }();
  return s;
}

IrMount IrMountOf(const RobotBody& body, const IrRangerMounts& ir, double side) {
  const double a = side * ir.outward_angle_deg * std::numbers::pi / 180.0;
  IrMount m;
  m.position_V = Eigen::Vector3d(body.front_x_m() + kIrWindowAhead_m, side * ir.lateral_offset_m, ir.mount_height_m);
  m.direction_V = Eigen::Vector3d(std::cos(a), std::sin(a), 0.0);
  m.yaw_rad = a;
  return m;
}

void RobotDescription::Validate() const { Declaration().Validate(*this); }

const Settings<RobotCalibration>& RobotCalibration::Declaration() {
  static const Settings<RobotCalibration> s = [] {
    Settings<RobotCalibration> s("calibration", "the onboard software's belief about the robot minus the truth");
    s.Field("ir_lateral_offset_m", &RobotCalibration::ir_lateral_offset_m, Range::Closed(-0.5, 0.5), "m",
            "each IR ranger is believed this much farther from the centre line than `sensors.ir.lateral_offset_m`");
    s.Field("ir_outward_angle_deg", &RobotCalibration::ir_outward_angle_deg, Range::Closed(-30, 30), "deg",
            "and turned this much farther outward than `sensors.ir.outward_angle_deg`");
    return s;
  }();
  return s;
}

RobotDescription RobotCalibration::Believed(const RobotDescription& truth) const {
  RobotDescription belief = truth;
  belief.ir.lateral_offset_m += ir_lateral_offset_m;
  belief.ir.outward_angle_deg += ir_outward_angle_deg;
  try {
    belief.Validate();
  } catch (const ConfigError& e) {
    throw ConfigError(fmt::format("calibration: the believed robot is not a robot: {}", e.what()));
  }
  return belief;
}

RobotCalibration RobotCalibration::FromYaml(YamlMap& root) { return Declaration().FromParent(root); }

RobotDescription RobotDescription::FromYaml(YamlMap& root) { return Declaration().FromParent(root); }

RobotDescription RobotDescription::LoadFile(const std::string& path) {
  YamlMap root = VehicleFile().Load(path);
  return FromYaml(root);
}

}  // namespace lagr
