// Path: a polyline in the world frame, footprint centre positions from start
// to goal, and its evaluation on a cost map with the planners' cost measure
// J = integral of (1 + cost) ds (planner/planning/cost_map.h).
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "planner/planning/cost_map.h"

namespace lagr::planner {

struct Path {
  std::vector<Eigen::Vector2d> points_W_m;

  bool empty() const { return points_W_m.size() < 2; }
  double Length() const;
  // The point `s_m` metres along the path (clamped to its ends).
  Eigen::Vector2d PointAt(double s_m) const;
  // Arc length of the point on the path closest to p (searching all segments).
  double ClosestArcLength(const Eigen::Vector2d& p_W_m) const;
  // The part from arc length s_m to the end.
  Path Suffix(double s_m) const;
  bool operator==(const Path&) const = default;
};

// Exact cost (segment cell walk); nullopt if any segment enters a lethal cell.
std::optional<double> ExactPathCost(const CostMap& map, const Path& path);

struct SampledPathCost {
  double cost = 0.0;              // sum of (1 + cost) * step over the samples
  int64_t lethal_samples = 0;     // samples inside a lethal cell or outside the grid
  int64_t samples = 0;
};
// Samples the path every step_m (the benchmark uses 5 mm) and counts samples in
// lethal cells: an independent check of the planners' exact collision walk.
SampledPathCost SamplePathCost(const CostMap& map, const Path& path, double step_m);

}  // namespace lagr::planner
