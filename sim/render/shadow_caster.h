// ShadowCaster: a box that casts a shadow but is never drawn -- the vehicle's
// own shadow (docs/cameras.md "Light and shadow"). The renderer draws no
// vehicle, so the static shadow map holds none; instead each view gets the
// vehicle's chassis as an oriented box at its pose of that frame, and every
// shadow-receiving fragment asks whether its ray toward the sun meets the box
// (Renderer::Draw). The box is only a shadow: a camera looking at the place
// where the vehicle stands sees the ground under it, as without a caster.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "vehicle/interface/robot_description.h"

namespace lagr::sim {

struct ShadowCaster {
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();  // box frame B: origin at the box's centre
  Eigen::Vector3d half_extents_m = Eigen::Vector3d::Zero();  // along B's axes
};

// The chassis box of `body` on a vehicle at X_WV: the physics' main box
// (the footprint less the bumper plate, width_m wide, from the ground
// clearance to height_m). Wheels, bumper plate and the camera mast are left
// out: at 320 x 240 the box is the shadow's shape.
ShadowCaster ChassisShadowCaster(const RobotBody& body, const Eigen::Isometry3d& X_WV);

}  // namespace lagr::sim
