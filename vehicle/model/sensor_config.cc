#include "vehicle/model/sensor_config.h"

#include "vehicle/interface/vehicle_file.h"

namespace lagr::vehicle {

const Settings<GpsConfig>& GpsConfig::Declaration() {
  static const Settings<GpsConfig> s = [] {
    Settings<GpsConfig> s("sensors.gps", "GPS fixes of the V origin");
    s.Field("rate_hz", &GpsConfig::rate_hz, Range::Closed(1, 50), "Hz", "fix rate (the LAGR receiver: 5–10 Hz)");
    s.Field("white_sigma_m", &GpsConfig::white_sigma_m, Range::Closed(0, 50), "m", "per-axis white noise");
    s.Field("bias_sigma_m", &GpsConfig::bias_sigma_m, Range::Closed(0, 50), "m", "per-axis stationary std of the bias");
    s.Field("bias_tau_s", &GpsConfig::bias_tau_s, Range::LeftOpen(0, 1e6), "s", "bias correlation time");
    s.Field("dropout_rate_per_s", &GpsConfig::dropout_rate_per_s, Range::Closed(0, 10), "1/s",
            "mean dropouts starting per second; 0 = none");
    s.Field("dropout_mean_s", &GpsConfig::dropout_mean_s, Range::LeftOpen(0, 600), "s", "mean dropout length");
    return s;
  }();
  return s;
}

const Settings<ImuConfig>& ImuConfig::Declaration() {
  static const Settings<ImuConfig> s = [] {
    Settings<ImuConfig> s("sensors.imu", "the INS at the centre of mass");
    s.Field("rate_hz", &ImuConfig::rate_hz, Range::Closed(1, 1000), "Hz", "sample rate");
    s.Field("accel_sigma_mps2", &ImuConfig::accel_sigma_mps2, Range::Closed(0, 10), "m/s²",
            "white noise per axis per sample");
    s.Field("accel_bias_sigma_mps2", &ImuConfig::accel_bias_sigma_mps2, Range::Closed(0, 10), "m/s²",
            "std of the per-axis turn-on bias");
    s.Field("gyro_sigma_radps", &ImuConfig::gyro_sigma_radps, Range::Closed(0, 1), "rad/s",
            "white noise per axis per sample");
    s.Field("gyro_bias_sigma_radps", &ImuConfig::gyro_bias_sigma_radps, Range::Closed(0, 1), "rad/s",
            "std of the per-axis turn-on bias");
    s.Field("tilt_correction_tau_s", &ImuConfig::tilt_correction_tau_s, Range::LeftOpen(0, 1e4), "s",
            "time constant of the roll/pitch levelling");
    return s;
  }();
  return s;
}

const Settings<EncoderConfig>& EncoderConfig::Declaration() {
  static const Settings<EncoderConfig> s = [] {
    Settings<EncoderConfig> s("sensors.encoders", "cumulative wheel encoder ticks per side");
    s.Field("rate_hz", &EncoderConfig::rate_hz, Range::Closed(1, 1000), "Hz", "sample rate");
    s.Field("ticks_per_rev", &EncoderConfig::ticks_per_rev, Range::Closed(1, 1 << 20), "ticks", "quantization");
    return s;
  }();
  return s;
}

const Settings<IrConfig>& IrConfig::Declaration() {
  static const Settings<IrConfig> s = [] {
    Settings<IrConfig> s("sensors.ir", "the two forward IR rangers");
    s.Field("rate_hz", &IrConfig::rate_hz, Range::Closed(1, 1000), "Hz", "sample rate");
    s.Include(IrRangerMounts::Declaration());
    s.Field("sigma_m", &IrConfig::sigma_m, Range::Closed(0, 1), "m", "range noise");
    return s;
  }();
  return s;
}

const Settings<BumperConfig>& BumperConfig::Declaration() {
  static const Settings<BumperConfig> s = [] {
    Settings<BumperConfig> s("sensors.bumper", "the physical front bumper");
    s.Field("rate_hz", &BumperConfig::rate_hz, Range::Closed(1, 1000), "Hz", "sample rate");
    return s;
  }();
  return s;
}

const Settings<MotorSensorConfig>& MotorSensorConfig::Declaration() {
  static const Settings<MotorSensorConfig> s = [] {
    Settings<MotorSensorConfig> s("sensors.motors", "motor current and the wheel-slip indicator");
    s.Field("rate_hz", &MotorSensorConfig::rate_hz, Range::Closed(1, 1000), "Hz", "sample rate");
    s.Field("current_sigma_a", &MotorSensorConfig::current_sigma_a, Range::Closed(0, 100), "A", "current sense noise");
    s.Field("slip_min_speed_mps", &MotorSensorConfig::slip_min_speed_mps, Range::LeftOpen(0, 10), "m/s",
            "below this wheel speed the indicator reads 0");
    return s;
  }();
  return s;
}

const Settings<SensorConfig>& SensorConfig::Declaration() {
  static const Settings<SensorConfig> s = [] {
    Settings<SensorConfig> s("sensors", "every sensor but the cameras, sampled on the simulation clock");
    s.Section(&SensorConfig::gps);
    s.Section(&SensorConfig::imu);
    s.Section(&SensorConfig::encoders);
    s.Section(&SensorConfig::ir);
    s.Section(&SensorConfig::bumper);
    s.Section(&SensorConfig::motors);
    return s;
  }();
  return s;
}

void SensorConfig::Validate() const { Declaration().Validate(*this); }

SensorConfig SensorConfig::FromYaml(YamlMap& root) { return Declaration().FromParent(root); }

SensorConfig SensorConfig::LoadFile(const std::string& path) {
  YamlMap root = VehicleFile().Load(path);
  return FromYaml(root);
}

}  // namespace lagr::vehicle
