#include "sim/world/polygon.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <set>
#include <vector>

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

namespace {

// Edge k of a closed boundary as a sweep segment: p is its lexicographically
// smaller end (by x, then y), q the other.
struct SweepSegment {
  Eigen::Vector2d p, q;
};

bool LexLess(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
}

// Where t lies against s's line, for an s that starts no later than t: +1
// above, -1 below, 0 on it (then t's far end decides). Orientation signs only,
// no division, so two segments that share an end compare by their directions.
int SideOf(const SweepSegment& s, const SweepSegment& t) {
  const int at_start = Sign(Cross(s.p, s.q, t.p));
  return at_start != 0 ? at_start : Sign(Cross(s.p, s.q, t.q));
}

}  // namespace

// Shamos and Hoey's sweep: the edges in the order they cross a vertical line
// swept left to right (lexicographically, so vertical edges are handled), with
// each edge checked against its neighbours when it enters and its two
// neighbours checked against each other when it leaves. The first intersection
// of any two edges shows up as two neighbours meeting, so O(n log n) finds one
// whenever there is one. Entering before leaving at a shared point, so edges
// that touch at an end are neighbours at that instant.
SelfIntersection FindSelfIntersection(const Polygon& polygon) {
  const auto& v = polygon.vertices_m;
  const int n = static_cast<int>(v.size());
  SelfIntersection result;
  if (n < 3) return result;
  std::vector<SweepSegment> seg(static_cast<size_t>(n));
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector2d& a = v[static_cast<size_t>(k)];
    const Eigen::Vector2d& b = v[static_cast<size_t>((k + 1) % n)];
    // A repeated point: the edges either side of the empty edge k touch, and
    // an edge with no direction has no place in the sweep's order.
    if (a == b) return {true, std::min(k, (k + 1) % n), std::max(k, (k + 1) % n)};
    seg[static_cast<size_t>(k)] = LexLess(b, a) ? SweepSegment{b, a} : SweepSegment{a, b};
  }
  // Edges i and j (i != j) meet in a way a simple polygon's edges do not.
  auto meet = [&](int i, int j) {
    if (i > j) std::swap(i, j);
    const Eigen::Vector2d& a = v[static_cast<size_t>(i)];
    const Eigen::Vector2d& b = v[static_cast<size_t>((i + 1) % n)];
    const Eigen::Vector2d& c = v[static_cast<size_t>(j)];
    const Eigen::Vector2d& d = v[static_cast<size_t>((j + 1) % n)];
    if (j == i + 1 || (i == 0 && j == n - 1)) {
      // Adjacent edges share one vertex; they meet improperly only if they
      // fold back collinearly (the far endpoint of one lies on the other).
      const Eigen::Vector2d& shared = (j == i + 1) ? b : a;
      const Eigen::Vector2d& far_a = (j == i + 1) ? a : b;
      const Eigen::Vector2d& far_b = (j == i + 1) ? d : c;
      return Sign(Cross(shared, far_a, far_b)) == 0 && (far_a - shared).dot(far_b - shared) > 0.0;
    }
    return SegmentsIntersect(a, b, c, d);
  };
  auto below = [&](int i, int j) {
    if (i == j) return false;
    const SweepSegment& a = seg[static_cast<size_t>(i)];
    const SweepSegment& b = seg[static_cast<size_t>(j)];
    const int side = !LexLess(b.p, a.p) ? SideOf(a, b) : -SideOf(b, a);
    return side != 0 ? side > 0 : i < j;  // collinear: by index, so the order stays strict
  };
  std::set<int, decltype(below)> active(below);
  std::vector<std::set<int, decltype(below)>::iterator> where(static_cast<size_t>(n));
  // Events: 2k enters edge k at seg[k].p, 2k + 1 leaves it at seg[k].q.
  std::vector<int> events(static_cast<size_t>(2 * n));
  for (int e = 0; e < 2 * n; ++e) events[static_cast<size_t>(e)] = e;
  auto point_of = [&](int e) -> const Eigen::Vector2d& {
    const SweepSegment& s = seg[static_cast<size_t>(e / 2)];
    return e % 2 == 0 ? s.p : s.q;
  };
  std::sort(events.begin(), events.end(), [&](int a, int b) {
    const Eigen::Vector2d& pa = point_of(a);
    const Eigen::Vector2d& pb = point_of(b);
    if (LexLess(pa, pb)) return true;
    if (LexLess(pb, pa)) return false;
    if (a % 2 != b % 2) return a % 2 == 0;  // entering first
    return a < b;
  });
  auto found = [&](int i, int j) {
    result = {true, std::min(i, j), std::max(i, j)};
    return result;
  };
  for (const int e : events) {
    const int k = e / 2;
    if (e % 2 == 0) {
      const auto it = active.insert(k).first;
      where[static_cast<size_t>(k)] = it;
      if (const auto next = std::next(it); next != active.end() && meet(k, *next)) return found(k, *next);
      if (it != active.begin() && meet(k, *std::prev(it))) return found(k, *std::prev(it));
    } else {
      const auto it = where[static_cast<size_t>(k)];
      const auto next = std::next(it);
      if (it != active.begin() && next != active.end() && meet(*std::prev(it), *next)) {
        return found(*std::prev(it), *next);
      }
      active.erase(it);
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
