// GridGeometry: the placement of a world-fixed east-north grid (W frame).
//
// Cell (ix, iy) covers [origin + ix*res, origin + (ix+1)*res) in east and the
// same in north; ix grows east, iy grows north. Shared by the world model, the
// cost map and the planners so that a cell index means the same place in all.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>

#include <Eigen/Core>

namespace lagr::planner {

struct CellIndex {
  int ix = 0;
  int iy = 0;
  bool operator==(const CellIndex&) const = default;
};

struct GridGeometry {
  Eigen::Vector2d origin_W_m = Eigen::Vector2d::Zero();  // south-west corner of cell (0, 0)
  double resolution_m = 0.2;
  int width = 0;   // cells east
  int height = 0;  // cells north

  // A grid covering [min_W, max_W] plus `margin_m` on every side.
  static GridGeometry Covering(const Eigen::Vector2d& min_W_m, const Eigen::Vector2d& max_W_m,
                               double margin_m, double resolution_m);

  int64_t cell_count() const { return static_cast<int64_t>(width) * height; }
  bool Contains(int ix, int iy) const { return ix >= 0 && iy >= 0 && ix < width && iy < height; }
  int64_t Flat(int ix, int iy) const { return static_cast<int64_t>(iy) * width + ix; }
  // The cell holding a point, or nullopt outside the grid.
  std::optional<CellIndex> CellOf(const Eigen::Vector2d& p_W_m) const {
    const double fx = (p_W_m.x() - origin_W_m.x()) / resolution_m;
    const double fy = (p_W_m.y() - origin_W_m.y()) / resolution_m;
    if (!(fx >= 0.0 && fy >= 0.0 && fx < width && fy < height)) return std::nullopt;
    return CellIndex{static_cast<int>(fx), static_cast<int>(fy)};
  }
  // The cells a box [p - half, p + half] touches, clipped to the grid: lo..hi
  // on each axis, both ends included; empty (lo > hi) where it misses the grid.
  struct CellRange {
    CellIndex lo, hi;
  };
  CellRange CellsCovering(const Eigen::Vector2d& p_W_m, double half_x_m, double half_y_m) const {
    const auto index = [&](double v_m, double origin_m) {
      return static_cast<int>(std::floor((v_m - origin_m) / resolution_m));
    };
    return {{std::max(0, index(p_W_m.x() - half_x_m, origin_W_m.x())),
             std::max(0, index(p_W_m.y() - half_y_m, origin_W_m.y()))},
            {std::min(width - 1, index(p_W_m.x() + half_x_m, origin_W_m.x())),
             std::min(height - 1, index(p_W_m.y() + half_y_m, origin_W_m.y()))}};
  }
  Eigen::Vector2d CenterOf(int ix, int iy) const {
    return origin_W_m + resolution_m * Eigen::Vector2d(ix + 0.5, iy + 0.5);
  }
  Eigen::Vector2d max_W_m() const {
    return origin_W_m + resolution_m * Eigen::Vector2d(width, height);
  }
  bool operator==(const GridGeometry&) const = default;
};

}  // namespace lagr::planner
