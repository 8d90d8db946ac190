// WheelEncoderSensor: cumulative quantized ticks of each side's wheel angle,
// floor(angle / 2 pi * ticks_per_rev). The encoders measure the wheels, not the
// ground: when the tyres slip, encoder distance grows that GPS does not confirm.
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>

#include "vehicle/interface/sensor_msgs.h"
#include "vehicle/model/sensor_config.h"

namespace lagr::vehicle {

class WheelEncoderSensor {
 public:
  WheelEncoderSensor(const EncoderConfig& options, double wheel_radius_m)
      : options_(options), wheel_radius_m_(wheel_radius_m) {}
  const EncoderConfig& options() const { return options_; }

  // Angles are the wheels' integrated angles since the last Reset.
  WheelEncoders Sample(double t_s, double left_angle_rad, double right_angle_rad) const {
    WheelEncoders e;
    e.t_s = t_s;
    e.left_ticks = Ticks(left_angle_rad);
    e.right_ticks = Ticks(right_angle_rad);
    e.ticks_per_rev = options_.ticks_per_rev;
    e.wheel_radius_m = wheel_radius_m_;
    return e;
  }

 private:
  int64_t Ticks(double angle_rad) const {
    return static_cast<int64_t>(std::floor(angle_rad / (2.0 * std::numbers::pi) * options_.ticks_per_rev));
  }
  const EncoderConfig options_;
  double wheel_radius_m_;
};

}  // namespace lagr::vehicle
