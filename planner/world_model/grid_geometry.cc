#include "planner/world_model/grid_geometry.h"

#include <stdexcept>

namespace lagr::planner {

GridGeometry GridGeometry::Covering(const Eigen::Vector2d& min_W_m, const Eigen::Vector2d& max_W_m,
                                    double margin_m, double resolution_m) {
  if (!(resolution_m > 0.0)) throw std::invalid_argument("GridGeometry: resolution must be positive");
  if (!(max_W_m.array() >= min_W_m.array()).all() || margin_m < 0.0)
    throw std::invalid_argument("GridGeometry: empty area or negative margin");
  GridGeometry g;
  g.resolution_m = resolution_m;
  // Snap the origin to a multiple of the resolution so that grids made for the
  // same course from slightly different bounds share cell boundaries.
  const Eigen::Vector2d lo = min_W_m.array() - margin_m;
  g.origin_W_m = (lo / resolution_m).array().floor() * resolution_m;
  const Eigen::Vector2d hi = max_W_m.array() + margin_m;
  g.width = static_cast<int>(std::ceil((hi.x() - g.origin_W_m.x()) / resolution_m));
  g.height = static_cast<int>(std::ceil((hi.y() - g.origin_W_m.y()) / resolution_m));
  if (g.width <= 0) g.width = 1;
  if (g.height <= 0) g.height = 1;
  return g;
}

}  // namespace lagr::planner
