// CourseTask: what the robot is told about a course before it starts, as LAGR
// teams were told: where it starts, the goal and how close counts, the time
// limit, the course's bounds, and the seed its own randomness derives from.
// Plain data: the course runner builds it from a world file, a robot log stores
// it, and the onboard software reads it from either.
#pragma once

#include <cstdint>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace lagr {

struct CourseTask {
  Eigen::Isometry3d X_WV_start = Eigen::Isometry3d::Identity();
  Eigen::Vector2d goal_W_m = Eigen::Vector2d::Zero();
  double goal_tolerance_m = 1.0;
  double time_limit_s = 600.0;
  uint64_t seed = 1;
  // The course area the robot may use: the world model covers it, and a
  // geofence of geofence_m inside its edge is marked as obstacle so no plan
  // leads off the terrain.
  Eigen::Vector2d area_min_W_m = Eigen::Vector2d(-50, -50);
  Eigen::Vector2d area_max_W_m = Eigen::Vector2d(50, 50);
  double geofence_m = 1.0;
};

}  // namespace lagr
