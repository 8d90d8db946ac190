// CoarseCostToGo: a cheap, near-admissible cost-to-go heuristic for the
// sampling planners. The cost map is pooled into coarse cells (1 m by default):
// a coarse cell weighs the cheapest (1 + cost) of its free fine cells and is
// blocked only when all of them are lethal, so the pooled map is optimistic.
// An exact 8-connected Dijkstra from the goal over it gives a cost-to-go at
// every coarse centre; a query divides it by 1/cos(22.5 deg) = 1.0824 (the
// most an 8-connected path can exceed a straight one) and subtracts half a
// coarse diagonal (the query point is not the centre). This is what steers
// BIT*'s search and the informed sampler into the right corridor on 100 m maps.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "planner/planning/cost_map.h"

namespace lagr::planner {

class CoarseCostToGo {
 public:
  CoarseCostToGo(const CostMap& map, const Eigen::Vector2d& goal_W_m, double coarse_resolution_m);

  // Heuristic cost from p to the goal; never negative; +inf where the coarse
  // map cannot reach the goal at all.
  double Estimate(const Eigen::Vector2d& p_W_m) const;
  // The unscaled coarse cost-to-go of p's coarse cell (+inf if unreachable).
  double CoarseCost(const Eigen::Vector2d& p_W_m) const;
  double resolution_m() const { return resolution_m_; }

 private:
  Eigen::Vector2d origin_W_m_;
  Eigen::Vector2d goal_W_m_;
  double resolution_m_ = 1.0;
  int width_ = 0;
  int height_ = 0;
  std::vector<double> cost_to_go_;
};

}  // namespace lagr::planner
