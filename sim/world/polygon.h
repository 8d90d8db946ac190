// Planar geometry on sim::Polygon: point-in-polygon (even-odd crossing rule),
// area (shoelace), proper segment intersection, self-intersection of a
// polygon's boundary (a sweep, O(n log n)), distances, and the footprints of
// oriented rectangles. Used by the world loader (validation), the heightfield
// (material raster) and ground truth (obstacle raster); all in world-frame metres.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "sim/world/world.h"

namespace lagr::sim {

// Axis-aligned bounding box; empty() when made from no points.
struct Box2 {
  Eigen::Vector2d min_m = Eigen::Vector2d::Constant(1e300);
  Eigen::Vector2d max_m = Eigen::Vector2d::Constant(-1e300);
  bool empty() const { return min_m.x() > max_m.x(); }
  bool Contains(const Eigen::Vector2d& p) const {
    return p.x() >= min_m.x() && p.x() <= max_m.x() && p.y() >= min_m.y() && p.y() <= max_m.y();
  }
};

Box2 BoundingBox(const Polygon& polygon);

// Signed shoelace area: positive for counter-clockwise vertices.
double SignedArea(const Polygon& polygon);
// Unsigned area in square metres.
double PolygonArea(const Polygon& polygon);

// True if p is strictly inside (points exactly on the boundary may go either way;
// callers needing a margin use DistanceToBoundary).
bool PointInPolygon(const Polygon& polygon, const Eigen::Vector2d& p);

// Distance from p to segment ab.
double DistanceToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b);
// Distance from p to the polygon's boundary (0 on it), whether p is inside or not.
double DistanceToBoundary(const Polygon& polygon, const Eigen::Vector2d& p);
// 0 inside, else the distance to the boundary.
double DistanceToPolygon(const Polygon& polygon, const Eigen::Vector2d& p);

// True if the closed segments ab and cd share at least one point (touching counts).
bool SegmentsIntersect(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                       const Eigen::Vector2d& d);

// A pair of edges (edge_a < edge_b) of the closed boundary that intersect,
// or found = false when the boundary is simple. Adjacent edges sharing a vertex
// are not counted, but two adjacent edges folding back onto each other
// (collinear overlap) are, and so is a vertex touching another edge. A sweep,
// O(n log n) in the n vertices: which pair is reported when several intersect
// is the sweep's first find, not necessarily the lowest-numbered.
struct SelfIntersection {
  bool found = false;
  int edge_a = -1;  // edge k joins vertex k and vertex k+1 (mod n)
  int edge_b = -1;
};
SelfIntersection FindSelfIntersection(const Polygon& polygon);
inline bool IsSelfIntersecting(const Polygon& polygon) { return FindSelfIntersection(polygon).found; }

// The four corners (counter-clockwise) of a rectangle centred at `centre_m`,
// `length_m` along `yaw_rad` and `width_m` across it.
Polygon OrientedRectangle(const Eigen::Vector2d& centre_m, double yaw_rad, double length_m, double width_m);

// True if the convex polygon `convex` overlaps the axis-aligned box (separating
// axis test; touching counts). Used to rasterize thin solids conservatively.
bool ConvexOverlapsBox(const Polygon& convex, const Box2& box);

// The ground footprint of a solid as a convex polygon: the rectangle of a box,
// fence, wall or bale; for a tree trunk and a rock, a 16-gon circumscribing
// the circle or ellipse (so the footprint never undercuts the true shape).
Polygon SolidFootprint(const SolidObstacle& solid);

}  // namespace lagr::sim
