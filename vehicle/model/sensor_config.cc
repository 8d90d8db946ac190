#include "vehicle/model/sensor_config.h"

#include <fmt/format.h>

#include "tools/common/config_error.h"

namespace lagr::vehicle {
namespace {

void RequirePositive(const char* name, double v) {
  if (!(v > 0.0)) throw ConfigError(fmt::format("{} ({}) must be positive", name, v));
}
void RequireNonNegative(const char* name, double v) {
  if (!(v >= 0.0)) throw ConfigError(fmt::format("{} ({}) must be >= 0", name, v));
}

}  // namespace

void SensorConfig::Validate() const {
  RequirePositive("sensors.gps.rate_hz", gps.rate_hz);
  RequireNonNegative("sensors.gps.white_sigma_m", gps.white_sigma_m);
  RequireNonNegative("sensors.gps.bias_sigma_m", gps.bias_sigma_m);
  RequirePositive("sensors.gps.bias_tau_s", gps.bias_tau_s);
  RequireNonNegative("sensors.gps.dropout_rate_per_s", gps.dropout_rate_per_s);
  RequirePositive("sensors.gps.dropout_mean_s", gps.dropout_mean_s);
  RequirePositive("sensors.imu.rate_hz", imu.rate_hz);
  RequireNonNegative("sensors.imu.accel_sigma_mps2", imu.accel_sigma_mps2);
  RequireNonNegative("sensors.imu.accel_bias_sigma_mps2", imu.accel_bias_sigma_mps2);
  RequireNonNegative("sensors.imu.gyro_sigma_radps", imu.gyro_sigma_radps);
  RequireNonNegative("sensors.imu.gyro_bias_sigma_radps", imu.gyro_bias_sigma_radps);
  RequirePositive("sensors.imu.tilt_correction_tau_s", imu.tilt_correction_tau_s);
  RequirePositive("sensors.encoders.rate_hz", encoders.rate_hz);
  if (encoders.ticks_per_rev < 1) {
    throw ConfigError(fmt::format("sensors.encoders.ticks_per_rev ({}) must be at least 1", encoders.ticks_per_rev));
  }
  RequirePositive("sensors.ir.rate_hz", ir.rate_hz);
  RequirePositive("sensors.ir.max_range_m", ir.max_range_m);
  RequireNonNegative("sensors.ir.sigma_m", ir.sigma_m);
  RequirePositive("sensors.ir.mount_height_m", ir.mount_height_m);
  RequirePositive("sensors.bumper.rate_hz", bumper.rate_hz);
  RequirePositive("sensors.motors.rate_hz", motors.rate_hz);
  RequireNonNegative("sensors.motors.current_sigma_a", motors.current_sigma_a);
  RequirePositive("sensors.motors.slip_min_speed_mps", motors.slip_min_speed_mps);
}

SensorConfig SensorConfig::FromYaml(YamlMap& root) {
  SensorConfig c;
  if (auto s = root.GetMap("sensors")) {
    if (auto m = s->GetMap("gps")) {
      GpsConfig& g = c.gps;
      g.rate_hz = m->Get("rate_hz", g.rate_hz, Range::Closed(1, 50));
      g.white_sigma_m = m->Get("white_sigma_m", g.white_sigma_m, Range::Closed(0, 50));
      g.bias_sigma_m = m->Get("bias_sigma_m", g.bias_sigma_m, Range::Closed(0, 50));
      g.bias_tau_s = m->Get("bias_tau_s", g.bias_tau_s, Range::LeftOpen(0, 1e6));
      g.dropout_rate_per_s = m->Get("dropout_rate_per_s", g.dropout_rate_per_s, Range::Closed(0, 10));
      g.dropout_mean_s = m->Get("dropout_mean_s", g.dropout_mean_s, Range::LeftOpen(0, 600));
      m->Finish();
    }
    if (auto m = s->GetMap("imu")) {
      ImuConfig& i = c.imu;
      i.rate_hz = m->Get("rate_hz", i.rate_hz, Range::Closed(1, 1000));
      i.accel_sigma_mps2 = m->Get("accel_sigma_mps2", i.accel_sigma_mps2, Range::Closed(0, 10));
      i.accel_bias_sigma_mps2 = m->Get("accel_bias_sigma_mps2", i.accel_bias_sigma_mps2, Range::Closed(0, 10));
      i.gyro_sigma_radps = m->Get("gyro_sigma_radps", i.gyro_sigma_radps, Range::Closed(0, 1));
      i.gyro_bias_sigma_radps = m->Get("gyro_bias_sigma_radps", i.gyro_bias_sigma_radps, Range::Closed(0, 1));
      i.tilt_correction_tau_s = m->Get("tilt_correction_tau_s", i.tilt_correction_tau_s, Range::LeftOpen(0, 1e4));
      m->Finish();
    }
    if (auto m = s->GetMap("encoders")) {
      c.encoders.rate_hz = m->Get("rate_hz", c.encoders.rate_hz, Range::Closed(1, 1000));
      c.encoders.ticks_per_rev = m->GetInt("ticks_per_rev", c.encoders.ticks_per_rev, Range::Closed(1, 1 << 20));
      m->Finish();
    }
    if (auto m = s->GetMap("ir")) {
      IrConfig& r = c.ir;
      r.rate_hz = m->Get("rate_hz", r.rate_hz, Range::Closed(1, 1000));
      r.max_range_m = m->Get("max_range_m", r.max_range_m, Range::LeftOpen(0, 10));
      r.sigma_m = m->Get("sigma_m", r.sigma_m, Range::Closed(0, 1));
      r.mount_height_m = m->Get("mount_height_m", r.mount_height_m, Range::LeftOpen(0, 2));
      r.lateral_offset_m = m->Get("lateral_offset_m", r.lateral_offset_m, Range::Closed(0, 2));
      r.outward_angle_deg = m->Get("outward_angle_deg", r.outward_angle_deg, Range::Closed(-90, 90));
      m->Finish();
    }
    if (auto m = s->GetMap("bumper")) {
      c.bumper.rate_hz = m->Get("rate_hz", c.bumper.rate_hz, Range::Closed(1, 1000));
      m->Finish();
    }
    if (auto m = s->GetMap("motors")) {
      MotorSensorConfig& o = c.motors;
      o.rate_hz = m->Get("rate_hz", o.rate_hz, Range::Closed(1, 1000));
      o.current_sigma_a = m->Get("current_sigma_a", o.current_sigma_a, Range::Closed(0, 100));
      o.slip_min_speed_mps = m->Get("slip_min_speed_mps", o.slip_min_speed_mps, Range::LeftOpen(0, 10));
      m->Finish();
    }
    s->Finish();
  }
  try {
    c.Validate();
  } catch (const ConfigError& e) {
    throw ConfigError(fmt::format("{}: {}", root.file(), e.what()));
  }
  return c;
}

SensorConfig SensorConfig::LoadFile(const std::string& path) {
  YamlMap root = YamlMap::LoadFile(path);
  return FromYaml(root);
}

}  // namespace lagr::vehicle
