// SensorConfig: the `sensors` section of vehicle/lagr.yaml, the rate and noise
// model of each non-camera sensor. Every sensor is sampled on the simulation
// clock: a reading is due on the first physics step at or after each multiple
// of 1 / rate_hz. The IR rangers' mounts are the robot's geometry
// (vehicle/interface/robot_description.h), which the onboard software reads
// from the same keys. docs/vehicle.md documents every key, unit, default and range.
#pragma once

#include <string>

#include "tools/common/settings.h"
#include "vehicle/interface/robot_description.h"

namespace lagr::vehicle {

struct GpsConfig {
  double rate_hz = 5.0;
  double white_sigma_m = 0.3;        // per axis, independent each fix
  double bias_sigma_m = 0.25;        // per axis, stationary std of the wandering bias
  double bias_tau_s = 100.0;         // correlation time of the bias (first-order Gauss-Markov)
  double dropout_rate_per_s = 0.0;   // mean number of dropouts starting per second (0 = none)
  double dropout_mean_s = 2.0;       // mean length of a dropout (exponential)

  static const Settings<GpsConfig>& Declaration();
};

struct ImuConfig {
  double rate_hz = 120.0;
  double accel_sigma_mps2 = 0.05;    // white noise per axis per sample
  double accel_bias_sigma_mps2 = 0.02;  // constant turn-on bias per axis, drawn once
  double gyro_sigma_radps = 0.005;   // white noise per axis per sample
  double gyro_bias_sigma_radps = 0.0005;  // constant turn-on bias per axis, drawn once
  double tilt_correction_tau_s = 2.0;  // roll/pitch levelled toward gravity with this time constant

  static const Settings<ImuConfig>& Declaration();
};

struct EncoderConfig {
  double rate_hz = 60.0;
  int ticks_per_rev = 1024;

  static const Settings<EncoderConfig>& Declaration();
};

// The IR rangers: their mounts and range (the robot's) and their sampling and noise.
struct IrConfig : IrRangerMounts {
  double rate_hz = 20.0;
  double sigma_m = 0.02;  // range noise

  static const Settings<IrConfig>& Declaration();
};

struct BumperConfig {
  double rate_hz = 60.0;

  static const Settings<BumperConfig>& Declaration();
};

struct MotorSensorConfig {
  double rate_hz = 60.0;
  double current_sigma_a = 0.1;      // current sense noise
  double slip_min_speed_mps = 0.05;  // below this wheel speed the slip indicator reads 0

  static const Settings<MotorSensorConfig>& Declaration();
};

struct SensorConfig {
  GpsConfig gps;
  ImuConfig imu;
  EncoderConfig encoders;
  IrConfig ir;
  BumperConfig bumper;
  MotorSensorConfig motors;

  void Validate() const;  // throws ConfigError naming the key and value
  // Decodes the `sensors` section of a vehicle file's root mapping, then validates.
  static SensorConfig FromYaml(YamlMap& root);
  static SensorConfig LoadFile(const std::string& path);
  static const Settings<SensorConfig>& Declaration();
};

}  // namespace lagr::vehicle
