// IrRangerSensor: the two forward infrared non-contact bumpers. Each is a ray
// cast from its mount on the bumper face (the robot's description,
// vehicle/interface/robot_description.h: mount height, +-lateral offset, turned
// outward by outward_angle_deg), against terrain, solids and brush (passable
// grass has no collision body, so IR sees through it here), with Gaussian range
// noise; nothing within max_range_m reads max_range_m.
#pragma once

#include <cstdint>
#include <random>

#include <Eigen/Geometry>

#include "sim/physics/physics_world.h"
#include "vehicle/interface/sensor_msgs.h"
#include "vehicle/model/sensor_config.h"

namespace lagr::vehicle {

class IrRangerSensor {
 public:
  // `body`: where the bumper face is, on which the sensors sit.
  IrRangerSensor(const IrConfig& options, const RobotBody& body, uint64_t seed);
  const IrConfig& options() const { return options_; }
  IrRanges Sample(double t_s, const Eigen::Isometry3d& X_WV, const sim::PhysicsWorld& physics);

 private:
  double Range(const Eigen::Isometry3d& X_WV, const sim::PhysicsWorld& physics, double side);
  const IrConfig options_;
  const IrMount mounts_[2];  // left, right
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace lagr::vehicle
