// BumperSensor: the physical front bumper switch. Pressed when a solid or brush
// touches the bumper plate in Bullet's contact manifolds at the sample time
// (SkidSteerVehicle::ComputeBumperContact); terrain and passable grass never
// press it.
#pragma once

#include "vehicle/interface/sensor_msgs.h"
#include "vehicle/sensor_config.h"
#include "vehicle/skid_steer_vehicle.h"

namespace lagr::vehicle {

class BumperSensor {
 public:
  explicit BumperSensor(const BumperConfig& options) : options_(options) {}
  const BumperConfig& options() const { return options_; }
  BumperState Sample(double t_s, const SkidSteerVehicle& vehicle) const {
    return BumperState{t_s, vehicle.ComputeBumperContact()};
  }

 private:
  const BumperConfig options_;
};

}  // namespace lagr::vehicle
