// ImuSensor: the INS. Measures, in the vehicle frame V, the specific force
// (acceleration minus gravity, so +g up at rest) and the angular rate, each
// with a constant turn-on bias (drawn once per axis from the configured bias
// sigma) plus white noise per sample. It integrates its own attitude from the
// measured rates (so its heading drifts with the gyro bias), levelling roll and
// pitch toward the gravity direction seen by the accelerometers with time
// constant tilt_correction_tau_s, as a strapdown AHRS does; yaw is not
// corrected (no magnetometer), and the pose filter fixes it with GPS.
#pragma once

#include <cstdint>
#include <random>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "vehicle/interface/sensor_msgs.h"
#include "vehicle/model/sensor_config.h"

namespace lagr::vehicle {

class ImuSensor {
 public:
  ImuSensor(const ImuConfig& options, double gravity_mps2, uint64_t seed);
  const ImuConfig& options() const { return options_; }

  // Starts the attitude integration at the true attitude (the robot is told
  // its start pose).
  void Initialize(double t_s, const Eigen::Matrix3d& R_WV);

  // A sample at t_s from the truth: attitude R_WV, angular rate in V, and the
  // linear acceleration of the sensor in W.
  ImuSample Sample(double t_s, const Eigen::Matrix3d& R_WV, const Eigen::Vector3d& omega_V,
                   const Eigen::Vector3d& accel_W);

  // A gyro bias step on top of the turn-on bias (a fault, vehicle/model/sensor_faults.h),
  // in force for the samples after this call until changed; zero: none.
  void SetFaultGyroBias(const Eigen::Vector3d& bias_radps) { fault_gyro_bias_ = bias_radps; }

  const Eigen::Vector3d& accel_bias() const { return accel_bias_; }
  const Eigen::Vector3d& gyro_bias() const { return gyro_bias_; }

 private:
  const ImuConfig options_;
  double gravity_mps2_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  Eigen::Vector3d accel_bias_;
  Eigen::Vector3d gyro_bias_;
  Eigen::Vector3d fault_gyro_bias_ = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_WV_ = Eigen::Quaterniond::Identity();
  double last_t_s_ = 0.0;
};

}  // namespace lagr::vehicle
