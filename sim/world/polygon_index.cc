#include "sim/world/polygon_index.h"

#include <algorithm>
#include <cmath>

namespace lagr::sim {

PolygonIndex::PolygonIndex(const Polygon& polygon) {
  const auto& v = polygon.vertices_m;
  const size_t n = v.size();
  edges_.reserve(n);
  double y1_m = 0.0;
  for (size_t k = 0; k < n; ++k) {
    edges_.push_back({v[k], v[(k + 1) % n]});
    y0_m_ = k == 0 ? v[k].y() : std::min(y0_m_, v[k].y());
    y1_m = k == 0 ? v[k].y() : std::max(y1_m, v[k].y());
  }
  // About four edges a band for an even boundary; an edge is listed in every
  // band it spans, so fewer bands when long edges would list too many (a comb
  // of tall teeth): at most eight entries an edge, and one band at the least.
  bands_ = static_cast<int>(std::clamp<size_t>(n / 4, 1, 1 << 20));
  std::vector<uint32_t> count;
  while (true) {
    band_m_ = y1_m > y0_m_ ? (y1_m - y0_m_) / bands_ : 1.0;
    count.assign(static_cast<size_t>(bands_), 0);
    size_t entries = 0;
    for (const Edge& e : edges_) {
      const int lo = Band(std::min(e.from_m.y(), e.to_m.y()));
      const int hi = Band(std::max(e.from_m.y(), e.to_m.y()));
      for (int b = lo; b <= hi; ++b) ++count[static_cast<size_t>(b)];
      entries += static_cast<size_t>(hi - lo + 1);
    }
    if (bands_ == 1 || entries <= 8 * n) break;
    bands_ = std::max(1, bands_ / 4);
  }
  band_start_.assign(static_cast<size_t>(bands_) + 1, 0);
  for (size_t b = 0; b < count.size(); ++b) band_start_[b + 1] = band_start_[b] + count[b];
  band_edges_.resize(band_start_.back());
  std::vector<uint32_t> fill(band_start_.begin(), band_start_.end() - 1);
  for (size_t k = 0; k < n; ++k) {
    const Edge& e = edges_[k];
    const int lo = Band(std::min(e.from_m.y(), e.to_m.y()));
    const int hi = Band(std::max(e.from_m.y(), e.to_m.y()));
    for (int b = lo; b <= hi; ++b) band_edges_[fill[static_cast<size_t>(b)]++] = static_cast<uint32_t>(k);
  }
}

// Monotone in y, so an edge spanning [y_lo, y_hi] is listed in the band of
// every y in between: the band of p holds every edge a ray from p can cross.
int PolygonIndex::Band(double y) const {
  const double b = std::floor((y - y0_m_) / band_m_);
  if (!(b > 0)) return 0;  // below the box, or NaN
  return b >= bands_ - 1 ? bands_ - 1 : static_cast<int>(b);
}

bool PolygonIndex::Contains(const Eigen::Vector2d& p) const {
  if (edges_.empty()) return false;
  const int band = Band(p.y());
  bool inside = false;
  for (uint32_t i = band_start_[static_cast<size_t>(band)]; i < band_start_[static_cast<size_t>(band) + 1]; ++i) {
    // PointInPolygon's test for its pair (vertex k + 1, vertex k), term for term.
    const Edge& e = edges_[band_edges_[i]];
    const Eigen::Vector2d& a = e.to_m;
    const Eigen::Vector2d& b = e.from_m;
    if ((a.y() > p.y()) != (b.y() > p.y())) {
      const double x_cross = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
      if (p.x() < x_cross) inside = !inside;
    }
  }
  return inside;
}

}  // namespace lagr::sim
