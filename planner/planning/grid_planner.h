// GridPlanner: the reference planner, for measurement. Exact 8-connected A*
// over cell centres of a CostMap, with the same cost measure as every other
// planner: an edge between neighbouring centres costs exactly the integral of
// (1 + cost) along it (half in each cell; a diagonal through a corner touches
// the side cells for zero length, so diagonals past a lethal side cell are not
// allowed). The octile-distance heuristic is consistent because every metre
// costs at least 1, so the result is the optimal 8-connected path. Any-angle
// planners can beat it by up to ~8 % on open ground (1 / cos 22.5 deg).
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "planner/planning/cost_map.h"
#include "planner/planning/path.h"

namespace lagr::planner {

struct GridPlan {
  Path path;             // start, cell centres, goal
  double cost = 0.0;     // ExactPathCost of `path`
  int64_t expanded = 0;  // cells popped from the queue
};

// nullopt when start or goal is lethal or no path exists.
std::optional<GridPlan> PlanOnGrid(const CostMap& map, const Eigen::Vector2d& start_W_m,
                                   const Eigen::Vector2d& goal_W_m);

// Exact cost-to-go from every cell centre to `goal_cell` over the 8-connected
// graph of a grid whose cells weigh `weight` per metre (<= 0 means blocked).
// Unreachable cells are +inf. Used by CoarseCostToGo.
std::vector<double> ComputeCostToGo(int width, int height, double resolution_m,
                                    const std::vector<float>& weight, CellIndex goal_cell);

}  // namespace lagr::planner
