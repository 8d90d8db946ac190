#include "vehicle/model/gps_sensor.h"

#include <cmath>

#include "vehicle/model/sample_clock.h"
#include "tools/common/seed_stream.h"

namespace lagr::vehicle {

GpsSensor::GpsSensor(const GpsConfig& options, const LocalTangentPlane& plane, uint64_t seed)
    : options_(options), plane_(plane), rng_(SeededStream(seed, 1)) {}

GpsFix GpsSensor::Sample(double t_s, const Eigen::Vector2d& true_en) {
  const double sb = options_.bias_sigma_m;
  if (!started_) {
    // One draw a statement, north first: the order in which a call's arguments
    // are evaluated is the compiler's choice, and the noise must not depend on it.
    const double north_m = sb * normal_(rng_);
    bias_m_ = Eigen::Vector2d(sb * normal_(rng_), north_m);  // stationary start
    started_ = true;
  } else {
    const double dt = std::max(0.0, t_s - last_t_s_);
    const double phi = std::exp(-dt / options_.bias_tau_s);
    const double q = sb * std::sqrt(1.0 - phi * phi);
    bias_m_.x() = phi * bias_m_.x() + q * normal_(rng_);
    bias_m_.y() = phi * bias_m_.y() + q * normal_(rng_);
    if (options_.dropout_rate_per_s > 0.0 && t_s >= dropout_until_s_ &&
        uniform_(rng_) < 1.0 - std::exp(-options_.dropout_rate_per_s * dt)) {
      dropout_until_s_ = t_s - options_.dropout_mean_s * std::log(1.0 - uniform_(rng_));
    }
  }
  last_t_s_ = t_s;
  const double sw = options_.white_sigma_m;
  const double noise_north_m = sw * normal_(rng_);  // north first, as above
  const Eigen::Vector2d noise(sw * normal_(rng_), noise_north_m);
  if (t_s < dropout_until_s_) {
    GpsFix stale = last_fix_;
    stale.t_s = t_s;
    stale.valid = false;
    return stale;
  }
  GpsFix fix;
  fix.t_s = t_s;
  fix.valid = true;
  fix.east_m = true_en.x() + bias_m_.x() + noise.x();
  fix.north_m = true_en.y() + bias_m_.y() + noise.y();
  fix.latitude_deg = plane_.LatitudeDeg(fix.north_m);
  fix.longitude_deg = plane_.LongitudeDeg(fix.east_m);
  fix.sigma_m = std::hypot(sw, sb);
  last_fix_ = fix;
  return fix;
}

}  // namespace lagr::vehicle
