#include "sim/world/polygon.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace lagr::sim {
namespace {

double Cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

int Sign(double v) { return (v > 0.0) - (v < 0.0); }

// q lies on segment ab, given that a, b, q are collinear.
bool OnSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& q) {
  return q.x() <= std::max(a.x(), b.x()) && q.x() >= std::min(a.x(), b.x()) && q.y() <= std::max(a.y(), b.y()) &&
         q.y() >= std::min(a.y(), b.y());
}

}  // namespace

Box2 BoundingBox(const Polygon& polygon) {
  Box2 box;
  for (const Eigen::Vector2d& v : polygon.vertices_m) {
    box.min_m = box.min_m.cwiseMin(v);
    box.max_m = box.max_m.cwiseMax(v);
  }
  return box;
}

double SignedArea(const Polygon& polygon) {
  const auto& v = polygon.vertices_m;
  const size_t n = v.size();
  double twice = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = v[i];
    const Eigen::Vector2d& b = v[(i + 1) % n];
    twice += a.x() * b.y() - b.x() * a.y();
  }
  return 0.5 * twice;
}

double PolygonArea(const Polygon& polygon) { return std::abs(SignedArea(polygon)); }

bool PointInPolygon(const Polygon& polygon, const Eigen::Vector2d& p) {
  const auto& v = polygon.vertices_m;
  const size_t n = v.size();
  bool inside = false;
  for (size_t i = 0, j = n - 1; i < n; j = i++) {
    const Eigen::Vector2d& a = v[i];
    const Eigen::Vector2d& b = v[j];
    if ((a.y() > p.y()) != (b.y() > p.y())) {
      const double x_cross = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
      if (p.x() < x_cross) inside = !inside;
    }
  }
  return inside;
}

double DistanceToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  if (len2 == 0.0) return (p - a).norm();
  const double t = std::clamp((p - a).dot(ab) / len2, 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

double DistanceToBoundary(const Polygon& polygon, const Eigen::Vector2d& p) {
  const auto& v = polygon.vertices_m;
  const size_t n = v.size();
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < n; ++i) best = std::min(best, DistanceToSegment(p, v[i], v[(i + 1) % n]));
  return best;
}

double DistanceToPolygon(const Polygon& polygon, const Eigen::Vector2d& p) {
  return PointInPolygon(polygon, p) ? 0.0 : DistanceToBoundary(polygon, p);
}

bool SegmentsIntersect(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                       const Eigen::Vector2d& d) {
  const int d1 = Sign(Cross(c, d, a));
  const int d2 = Sign(Cross(c, d, b));
  const int d3 = Sign(Cross(a, b, c));
  const int d4 = Sign(Cross(a, b, d));
  if (d1 * d2 < 0 && d3 * d4 < 0) return true;
  if (d1 == 0 && OnSegment(c, d, a)) return true;
  if (d2 == 0 && OnSegment(c, d, b)) return true;
  if (d3 == 0 && OnSegment(a, b, c)) return true;
  if (d4 == 0 && OnSegment(a, b, d)) return true;
  return false;
}

SelfIntersection FindSelfIntersection(const Polygon& polygon) {
  const auto& v = polygon.vertices_m;
  const int n = static_cast<int>(v.size());
  SelfIntersection result;
  if (n < 3) return result;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = v[i];
    const Eigen::Vector2d& b = v[(i + 1) % n];
    for (int j = i + 1; j < n; ++j) {
      const Eigen::Vector2d& c = v[j];
      const Eigen::Vector2d& d = v[(j + 1) % n];
      const bool adjacent = (j == i + 1) || (i == 0 && j == n - 1);
      if (adjacent) {
        // Adjacent edges share one vertex; they intersect improperly only if they
        // fold back collinearly (the far endpoint of one lies on the other).
        const Eigen::Vector2d& shared = (j == i + 1) ? b : a;
        const Eigen::Vector2d& far_a = (j == i + 1) ? a : b;
        const Eigen::Vector2d& far_b = (j == i + 1) ? d : c;
        const bool collinear = Sign(Cross(shared, far_a, far_b)) == 0;
        const bool folds = collinear && (far_a - shared).dot(far_b - shared) > 0.0;
        if (folds) {
          result = {true, i, j};
          return result;
        }
        continue;
      }
      if (SegmentsIntersect(a, b, c, d)) {
        result = {true, i, j};
        return result;
      }
    }
  }
  return result;
}

Polygon OrientedRectangle(const Eigen::Vector2d& centre_m, double yaw_rad, double length_m, double width_m) {
  const Eigen::Vector2d u(std::cos(yaw_rad), std::sin(yaw_rad));
  const Eigen::Vector2d w(-u.y(), u.x());
  const Eigen::Vector2d hu = 0.5 * length_m * u;
  const Eigen::Vector2d hw = 0.5 * width_m * w;
  Polygon p;
  p.vertices_m = {centre_m - hu - hw, centre_m + hu - hw, centre_m + hu + hw, centre_m - hu + hw};
  return p;
}

bool ConvexOverlapsBox(const Polygon& convex, const Box2& box) {
  const auto& v = convex.vertices_m;
  const Box2 pb = BoundingBox(convex);
  // Box axes.
  if (pb.max_m.x() < box.min_m.x() || pb.min_m.x() > box.max_m.x()) return false;
  if (pb.max_m.y() < box.min_m.y() || pb.min_m.y() > box.max_m.y()) return false;
  // Polygon edge normals.
  const Eigen::Vector2d corners[4] = {box.min_m, {box.max_m.x(), box.min_m.y()}, box.max_m,
                                      {box.min_m.x(), box.max_m.y()}};
  const size_t n = v.size();
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d e = v[(i + 1) % n] - v[i];
    const Eigen::Vector2d axis(-e.y(), e.x());
    double pmin = 1e300, pmax = -1e300, bmin = 1e300, bmax = -1e300;
    for (const Eigen::Vector2d& q : v) {
      const double s = axis.dot(q);
      pmin = std::min(pmin, s);
      pmax = std::max(pmax, s);
    }
    for (const Eigen::Vector2d& q : corners) {
      const double s = axis.dot(q);
      bmin = std::min(bmin, s);
      bmax = std::max(bmax, s);
    }
    if (pmax < bmin || bmax < pmin) return false;
  }
  return true;
}

Polygon SolidFootprint(const SolidObstacle& solid) {
  if (solid.kind != SolidKind::kTree && solid.kind != SolidKind::kRock) {
    return OrientedRectangle(solid.position_m, solid.yaw_rad, solid.size_m.x(), solid.size_m.y());
  }
  constexpr int kSides = 16;
  // Circumscribed: the apothem equals the radius.
  const double grow = 1.0 / std::cos(std::numbers::pi / kSides);
  const double rx = 0.5 * solid.size_m.x() * grow;
  const double ry = 0.5 * (solid.kind == SolidKind::kTree ? solid.size_m.x() : solid.size_m.y()) * grow;
  const double c = std::cos(solid.yaw_rad);
  const double s = std::sin(solid.yaw_rad);
  Polygon p;
  for (int k = 0; k < kSides; ++k) {
    const double a = 2.0 * std::numbers::pi * k / kSides;
    const double lx = rx * std::cos(a);
    const double ly = ry * std::sin(a);
    p.vertices_m.emplace_back(solid.position_m.x() + c * lx - s * ly, solid.position_m.y() + s * lx + c * ly);
  }
  return p;
}

}  // namespace lagr::sim
