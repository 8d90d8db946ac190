#include "vehicle/model/motor_state_sensor.h"

#include <algorithm>
#include <cmath>

#include "vehicle/model/sample_clock.h"
#include "tools/common/seed_stream.h"

namespace lagr::vehicle {

MotorStateSensor::MotorStateSensor(const MotorSensorConfig& options, uint64_t seed)
    : options_(options), rng_(SeededStream(seed, 4)) {}

MotorState MotorStateSensor::Sample(double t_s, const SkidSteerVehicle& vehicle) {
  MotorState m;
  m.t_s = t_s;
  const double r = vehicle.config().drive.wheel_radius_m;
  double slip = 0.0;
  for (auto s : {SkidSteerVehicle::kLeft, SkidSteerVehicle::kRight}) {
    const DriveSideState& side = vehicle.side(s);
    const double wheel_speed = std::abs(side.omega_radps * r);
    if (wheel_speed < options_.slip_min_speed_mps) continue;
    slip = std::max(slip, std::clamp(1.0 - std::abs(side.ground_speed_mps) / wheel_speed, 0.0, 1.0));
  }
  m.slip = slip;
  m.left_current_a = vehicle.side(SkidSteerVehicle::kLeft).current_a + options_.current_sigma_a * normal_(rng_);
  m.right_current_a = vehicle.side(SkidSteerVehicle::kRight).current_a + options_.current_sigma_a * normal_(rng_);
  return m;
}

}  // namespace lagr::vehicle
