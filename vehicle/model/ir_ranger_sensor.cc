#include "vehicle/model/ir_ranger_sensor.h"

#include <algorithm>

#include "vehicle/model/sample_clock.h"
#include "tools/common/seed_stream.h"

namespace lagr::vehicle {

IrRangerSensor::IrRangerSensor(const IrConfig& options, const RobotBody& body, uint64_t seed)
    : options_(options),
      mounts_{IrMountOf(body, options, 1.0), IrMountOf(body, options, -1.0)},
      rng_(SeededStream(seed, 3)) {}

double IrRangerSensor::Range(const Eigen::Isometry3d& X_WV, const sim::PhysicsWorld& physics, double side) {
  const IrMount& m = mounts_[side > 0 ? 0 : 1];
  const Eigen::Vector3d from_W = X_WV * m.position_V;
  const Eigen::Vector3d to_W = X_WV * (m.position_V + options_.max_range_m * m.direction_V);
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
