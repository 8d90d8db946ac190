// BumperSensor: the physical front bumper switch. Pressed when a solid or brush
// touched the bumper plate in Bullet's contact manifolds on any physics step
// since the previous reading (SkidSteerVehicle::ComputeBumperContact, latched
// like a switch polled by an interrupt, so a brief touch between readings is
// not lost); terrain and passable grass never press it.
#pragma once

#include "vehicle/interface/sensor_msgs.h"
#include "vehicle/model/sensor_config.h"
#include "vehicle/model/skid_steer_vehicle.h"

namespace lagr::vehicle {

class BumperSensor {
 public:
  explicit BumperSensor(const BumperConfig& options) : options_(options) {}
  const BumperConfig& options() const { return options_; }
  // Every physics step.
  void Observe(const SkidSteerVehicle& vehicle) { latched_ = latched_ || vehicle.ComputeBumperContact(); }
  // At the reading's time; clears the latch.
  BumperState Sample(double t_s) {
    const BumperState s{t_s, latched_};
    latched_ = false;
    return s;
  }

 private:
  const BumperConfig options_;
  bool latched_ = false;
};

}  // namespace lagr::vehicle
