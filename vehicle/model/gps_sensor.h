// GpsSensor: fixes of the vehicle origin's horizontal position. Per axis, the
// error is white Gaussian noise (white_sigma_m) plus a slowly wandering bias, a
// first-order Gauss-Markov process b' = -b / tau + w, discretized exactly
// between fixes (b <- e^(-dt/tau) b + sigma_b sqrt(1 - e^(-2 dt/tau)) n) so its
// stationary std is bias_sigma_m at any rate. Optional dropouts start as a
// Poisson process and last an exponential time; during one the fix is invalid.
// East/north are converted to latitude/longitude on the world's tangent plane.
#pragma once

#include <cstdint>
#include <random>

#include <Eigen/Core>

#include "vehicle/interface/sensor_msgs.h"
#include "vehicle/model/local_tangent_plane.h"
#include "vehicle/model/sensor_config.h"

namespace lagr::vehicle {

class GpsSensor {
 public:
  GpsSensor(const GpsConfig& options, const LocalTangentPlane& plane, uint64_t seed);
  const GpsConfig& options() const { return options_; }
  // A fix at t_s of the true east/north position.
  GpsFix Sample(double t_s, const Eigen::Vector2d& true_east_north_m);
  const Eigen::Vector2d& bias_m() const { return bias_m_; }

 private:
  const GpsConfig options_;
  LocalTangentPlane plane_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
  Eigen::Vector2d bias_m_ = Eigen::Vector2d::Zero();
  double last_t_s_ = 0.0;
  bool started_ = false;
  double dropout_until_s_ = -1.0;
  GpsFix last_fix_;
};

}  // namespace lagr::vehicle
