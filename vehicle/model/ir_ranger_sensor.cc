#include "vehicle/model/ir_ranger_sensor.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "vehicle/model/sample_clock.h"
#include "tools/common/seed_stream.h"

namespace lagr::vehicle {

IrRangerSensor::IrRangerSensor(const IrConfig& options, double front_x_m, uint64_t seed)
    : options_(options), front_x_m_(front_x_m), rng_(SeededStream(seed, 3)) {}

double IrRangerSensor::Range(const Eigen::Isometry3d& X_WV, const sim::PhysicsWorld& physics, double side) {
  const double a = side * options_.outward_angle_deg * std::numbers::pi / 180.0;
  // A hair in front of the bumper face so the ray never starts inside the chassis.
  const Eigen::Vector3d from_V(front_x_m_ + 0.005, side * options_.lateral_offset_m, options_.mount_height_m);
  const Eigen::Vector3d dir_V(std::cos(a), std::sin(a), 0.0);
  const Eigen::Vector3d from_W = X_WV * from_V;
  const Eigen::Vector3d to_W = X_WV * (from_V + options_.max_range_m * dir_V);
  const auto hit = physics.CastRay(from_W, to_W,
                                   sim::collision_group::kTerrain | sim::collision_group::kSolid |
                                       sim::collision_group::kBrush);
  if (!hit) return options_.max_range_m;
  return std::clamp(hit->distance_m + options_.sigma_m * normal_(rng_), 0.0, options_.max_range_m);
}

IrRanges IrRangerSensor::Sample(double t_s, const Eigen::Isometry3d& X_WV, const sim::PhysicsWorld& physics) {
  IrRanges r;
  r.t_s = t_s;
  r.max_range_m = options_.max_range_m;
  r.left_range_m = Range(X_WV, physics, +1.0);
  r.right_range_m = Range(X_WV, physics, -1.0);
  return r;
}

}  // namespace lagr::vehicle
