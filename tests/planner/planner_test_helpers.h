// Shared fixtures of the planner tests: hand-made cost maps and a kinematic
// unicycle (skid steer without slip) to close the loop around the follower
// and reflexes. The unicycle is a unit-test plant for the controllers, not a
// stand-in for the Bullet vehicle (that integration test lives with the vehicle).
#pragma once

#include <limits>
#include <vector>

#include <Eigen/Core>

#include "planner/planning/cost_map.h"
#include "planner/world_model/grid_geometry.h"
#include "planner/planner_options.h"
#include "vehicle/interface/command_msgs.h"

namespace lagr::planner::testing {

constexpr float kLethal = std::numeric_limits<float>::infinity();

// A raw cost grid, size_x by size_y metres at `res`, origin at (0, 0).
struct RawMap {
  GridGeometry geometry;
  std::vector<float> cost;

  RawMap(double size_x_m, double size_y_m, double res = 0.2, float fill = 0.0f);
  // Sets every cell whose centre lies in the box [x0, x1] x [y0, y1].
  RawMap& Box(double x0, double y0, double x1, double y1, float value);
  CostMap Build(const CostMapOptions& options = {}) const;
};

// Options without inflation: hand-made maps mean exactly what they say.
CostMapOptions NoInflation();

struct Unicycle {
  double x = 0.0, y = 0.0, yaw = 0.0, t = 0.0;
  double track_m = 0.6;
  double v = 0.0, w = 0.0;
  // Applies the wheel command for dt (first-order, no slip).
  void Step(const WheelCommand& c, double dt);
  PoseEstimate Pose() const;
  Eigen::Vector2d position() const { return {x, y}; }
};

}  // namespace lagr::planner::testing
