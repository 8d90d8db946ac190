// Shared by the polygon and world loader tests: large polygons made to order,
// for checking that the sweep, the band index and the world loader stay right
// at the sizes the limits allow (docs/worlds.md "Limits").
#pragma once

#include <string>

#include <Eigen/Core>

#include "sim/world/world.h"

namespace lagr::sim::testing {

// A simple, non-convex polygon of `points` vertices around `centre_m`: a circle
// of `radius_m` with 37 waves of 8 %, smooth, so any four consecutive vertices
// are in convex position.
Polygon WavyCircle(int points, double radius_m, const Eigen::Vector2d& centre_m = Eigen::Vector2d::Zero());

// The vertices as a YAML flow list, "[[x, y], ...]", each number exact.
std::string PointListYaml(const Polygon& polygon);

}  // namespace lagr::sim::testing
