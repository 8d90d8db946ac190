// PolygonIndex: a polygon's edges bucketed into horizontal bands, for the many
// point-in-polygon tests of a raster (materials at the heightfield's vertices,
// vegetation in the true map, grass blades). Contains(p) counts exactly the
// crossings PointInPolygon counts, with the same arithmetic, so the answer is
// the same bit for bit; it only looks at the edges of p's band instead of all
// of them, which makes a polygon of the largest allowed size (docs/worlds.md
// "Limits") as cheap to rasterize as a small one.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "sim/world/world.h"

namespace lagr::sim {

class PolygonIndex {
 public:
  explicit PolygonIndex(const Polygon& polygon);

  // PointInPolygon(polygon, p), in time proportional to the edges in p's band.
  bool Contains(const Eigen::Vector2d& p) const;

  int band_count() const { return bands_; }

 private:
  int Band(double y) const;

  // Edge k runs from vertex k to vertex k + 1 (mod n): from_m and to_m.
  struct Edge {
    Eigen::Vector2d from_m;
    Eigen::Vector2d to_m;
  };
  std::vector<Edge> edges_;
  double y0_m_ = 0.0;
  double band_m_ = 1.0;
  int bands_ = 1;
  // Band b holds the edges band_edges_[band_start_[b] .. band_start_[b + 1]).
  std::vector<uint32_t> band_start_;
  std::vector<uint32_t> band_edges_;
};

}  // namespace lagr::sim
