#include "vehicle/model/imu_sensor.h"

#include <algorithm>
#include <cmath>

#include "vehicle/model/sample_clock.h"
#include "tools/common/seed_stream.h"

namespace lagr::vehicle {

ImuSensor::ImuSensor(const ImuConfig& options, double gravity_mps2, uint64_t seed)
    : options_(options), gravity_mps2_(gravity_mps2), rng_(SeededStream(seed, 2)) {
  for (int i = 0; i < 3; ++i) accel_bias_[i] = options_.accel_bias_sigma_mps2 * normal_(rng_);
  for (int i = 0; i < 3; ++i) gyro_bias_[i] = options_.gyro_bias_sigma_radps * normal_(rng_);
}

void ImuSensor::Initialize(double t_s, const Eigen::Matrix3d& R_WV) {
  q_WV_ = Eigen::Quaterniond(R_WV).normalized();
  last_t_s_ = t_s;
}

ImuSample ImuSensor::Sample(double t_s, const Eigen::Matrix3d& R_WV, const Eigen::Vector3d& omega_V,
                            const Eigen::Vector3d& accel_W) {
  ImuSample s;
  s.t_s = t_s;
  const Eigen::Vector3d g_W(0, 0, -gravity_mps2_);
  const Eigen::Vector3d specific_force_V = R_WV.transpose() * (accel_W - g_W);
  const double sa = options_.accel_sigma_mps2, sg = options_.gyro_sigma_radps;
  for (int i = 0; i < 3; ++i) s.accel_mps2[i] = specific_force_V[i] + accel_bias_[i] + sa * normal_(rng_);
  for (int i = 0; i < 3; ++i) s.gyro_radps[i] = omega_V[i] + gyro_bias_[i] + sg * normal_(rng_);
  if (!fault_gyro_bias_.isZero()) s.gyro_radps += fault_gyro_bias_;  // only then: no fault, no change to a bit

  // Strapdown integration of the measured rate (body-frame increment).
  const double dt = std::max(0.0, t_s - last_t_s_);
  last_t_s_ = t_s;
  const Eigen::Vector3d dtheta = s.gyro_radps * dt;
  if (dtheta.norm() > 0) {
    q_WV_ = (q_WV_ * Eigen::Quaterniond(Eigen::AngleAxisd(dtheta.norm(), dtheta.normalized()))).normalized();
  }
  // Levelling: rotate the estimated "up" toward the accelerometers' gravity
  // direction by a fraction dt / tau of the angle between them (yaw untouched).
  const Eigen::Vector3d up_meas_V = s.accel_mps2.normalized();
  const Eigen::Vector3d up_est_V = q_WV_.conjugate() * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d axis = up_est_V.cross(up_meas_V);
  const double sin_angle = axis.norm();
  if (sin_angle > 1e-12) {
    const double angle = std::atan2(sin_angle, up_est_V.dot(up_meas_V));
    const double gain = std::min(1.0, dt / options_.tilt_correction_tau_s);
    // Rotating the body estimate by -angle about axis (in V) moves up_est toward up_meas.
    q_WV_ = (q_WV_ * Eigen::Quaterniond(Eigen::AngleAxisd(-gain * angle, axis / sin_angle))).normalized();
  }
  const Eigen::Matrix3d R = q_WV_.toRotationMatrix();
  s.yaw_rad = std::atan2(R(1, 0), R(0, 0));
  s.pitch_rad = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  s.roll_rad = std::atan2(R(2, 1), R(2, 2));
  return s;
}

}  // namespace lagr::vehicle
