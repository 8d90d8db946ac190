// MotorStateSensor: each side's motor current (signed: positive driving
// forward) with sense noise, and a wheel-slip indicator. On the robot the slip
// indicator comes from encoders versus the INS; here it is computed from the
// same quantities without their noise: per side, 1 - |ground speed| / |wheel
// surface speed| (clamped to [0, 1], 0 below slip_min_speed_mps), the larger
// side reported. 0 rolls cleanly, 1 spins in place.
#pragma once

#include <cstdint>
#include <random>

#include "vehicle/interface/sensor_msgs.h"
#include "vehicle/model/sensor_config.h"
#include "vehicle/model/skid_steer_vehicle.h"

namespace lagr::vehicle {

class MotorStateSensor {
 public:
  MotorStateSensor(const MotorSensorConfig& options, uint64_t seed);
  const MotorSensorConfig& options() const { return options_; }
  MotorState Sample(double t_s, const SkidSteerVehicle& vehicle);

 private:
  const MotorSensorConfig options_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace lagr::vehicle
