#include "planner/planning/coarse_cost_to_go.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "planner/planning/grid_planner.h"

namespace lagr::planner {

CoarseCostToGo::CoarseCostToGo(const CostMap& map, const Eigen::Vector2d& goal_W_m, double coarse_resolution_m)
    : goal_W_m_(goal_W_m) {
  const GridGeometry& g = map.geometry();
  const int k = std::max(1, static_cast<int>(std::lround(coarse_resolution_m / g.resolution_m)));
  resolution_m_ = k * g.resolution_m;
  origin_W_m_ = g.origin_W_m;
  width_ = (g.width + k - 1) / k;
  height_ = (g.height + k - 1) / k;
  std::vector<float> weight(static_cast<size_t>(width_) * height_, std::numeric_limits<float>::infinity());
  for (int iy = 0; iy < g.height; ++iy) {
    for (int ix = 0; ix < g.width; ++ix) {
      if (map.IsLethal(ix, iy)) continue;
      float& w = weight[static_cast<size_t>(iy / k) * width_ + ix / k];
      w = std::min(w, 1.0f + map.Cost(ix, iy));
    }
  }
  for (float& w : weight)
    if (!std::isfinite(w)) w = 0.0f;  // all lethal: blocked
  const Eigen::Vector2d rel = (goal_W_m - origin_W_m_) / resolution_m_;
  const CellIndex goal_cell{std::clamp(static_cast<int>(std::floor(rel.x())), 0, width_ - 1),
                            std::clamp(static_cast<int>(std::floor(rel.y())), 0, height_ - 1)};
  cost_to_go_ = ComputeCostToGo(width_, height_, resolution_m_, weight, goal_cell);
}

double CoarseCostToGo::CoarseCost(const Eigen::Vector2d& p) const {
  const Eigen::Vector2d rel = (p - origin_W_m_) / resolution_m_;
  const int ix = std::clamp(static_cast<int>(std::floor(rel.x())), 0, width_ - 1);
  const int iy = std::clamp(static_cast<int>(std::floor(rel.y())), 0, height_ - 1);
  return cost_to_go_[static_cast<size_t>(iy) * width_ + ix];
}

double CoarseCostToGo::Estimate(const Eigen::Vector2d& p) const {
  const double c = CoarseCost(p);
  if (!std::isfinite(c)) return c;
  constexpr double kOctileExcess = 1.0823922002923940;  // 1 / cos(22.5 deg)
  // Never below the straight-line distance, which is itself admissible.
  return std::max((p - goal_W_m_).norm(), c / kOctileExcess - 0.7072 * resolution_m_);
}

}  // namespace lagr::planner
