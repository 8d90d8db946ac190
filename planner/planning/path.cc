#include "planner/planning/path.h"

#include <algorithm>
#include <cmath>

namespace lagr::planner {

double Path::Length() const {
  double s = 0.0;
  for (size_t i = 1; i < points_W_m.size(); ++i) s += (points_W_m[i] - points_W_m[i - 1]).norm();
  return s;
}

Eigen::Vector2d Path::PointAt(double s_m) const {
  if (points_W_m.empty()) return Eigen::Vector2d::Zero();
  if (s_m <= 0.0) return points_W_m.front();
  for (size_t i = 1; i < points_W_m.size(); ++i) {
    const double l = (points_W_m[i] - points_W_m[i - 1]).norm();
    if (s_m <= l && l > 0.0) return points_W_m[i - 1] + (s_m / l) * (points_W_m[i] - points_W_m[i - 1]);
    s_m -= l;
  }
  return points_W_m.back();
}

double Path::ClosestArcLength(const Eigen::Vector2d& p) const {
  double best_d2 = std::numeric_limits<double>::infinity(), best_s = 0.0, s = 0.0;
  for (size_t i = 1; i < points_W_m.size(); ++i) {
    const Eigen::Vector2d a = points_W_m[i - 1], ab = points_W_m[i] - a;
    const double l2 = ab.squaredNorm();
    const double u = l2 > 0.0 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
    const double d2 = (a + u * ab - p).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best_s = s + u * std::sqrt(l2);
    }
    s += std::sqrt(l2);
  }
  return best_s;
}

Path Path::Suffix(double s_m) const {
  Path out;
  if (points_W_m.empty()) return out;
  out.points_W_m.push_back(PointAt(s_m));
  double s = 0.0;
  for (size_t i = 1; i < points_W_m.size(); ++i) {
    s += (points_W_m[i] - points_W_m[i - 1]).norm();
    if (s > s_m + 1e-9) out.points_W_m.push_back(points_W_m[i]);
  }
  if (out.points_W_m.size() == 1) out.points_W_m.push_back(points_W_m.back());
  return out;
}

std::optional<double> ExactPathCost(const CostMap& map, const Path& path) {
  double total = 0.0;
  for (size_t i = 1; i < path.points_W_m.size(); ++i) {
    const auto c = map.SegmentCost(path.points_W_m[i - 1], path.points_W_m[i]);
    if (!c) return std::nullopt;
    total += *c;
  }
  return total;
}

SampledPathCost SamplePathCost(const CostMap& map, const Path& path, double step_m) {
  SampledPathCost out;
  for (size_t i = 1; i < path.points_W_m.size(); ++i) {
    const Eigen::Vector2d a = path.points_W_m[i - 1], b = path.points_W_m[i];
    const double l = (b - a).norm();
    const int n = std::max(1, static_cast<int>(std::ceil(l / step_m)));
    const double ds = l / n;
    for (int k = 0; k <= n; ++k) {
      if (k == 0 && i > 1) continue;  // shared with the previous segment's end
      const Eigen::Vector2d p = a + (static_cast<double>(k) / n) * (b - a);
      ++out.samples;
      const double c = map.CostAt(p);
      if (!std::isfinite(c)) {
        ++out.lethal_samples;
        continue;
      }
      // Midpoint rule: each interior sample carries one step of length.
      if (k > 0) out.cost += ds * (1.0 + map.CostAt(a + ((k - 0.5) / n) * (b - a)));
    }
  }
  return out;
}

}  // namespace lagr::planner
