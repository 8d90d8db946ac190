#include "sim/render/shadow_caster.h"

namespace lagr::sim {

ShadowCaster ChassisShadowCaster(const RobotBody& body, const Eigen::Isometry3d& X_WV) {
  ShadowCaster c;
  // The physics' main chassis box (vehicle/model/skid_steer_vehicle.cc): the
  // footprint less the bumper plate in front of it.
  const double length_m = body.length_m - body.bumper_depth_m;
  c.half_extents_m = 0.5 * Eigen::Vector3d(length_m, body.width_m, body.height_m - body.ground_clearance_m);
  Eigen::Isometry3d X_VB = Eigen::Isometry3d::Identity();
  X_VB.translation() = Eigen::Vector3d(-0.5 * body.bumper_depth_m, 0, 0.5 * (body.height_m + body.ground_clearance_m));
  c.X_WB = X_WV * X_VB;
  return c;
}

}  // namespace lagr::sim
