#include "sim/world/polygon.h"

#include <cmath>
#include <numbers>
#include <random>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "sim/world/polygon_index.h"
#include "tests/sim/polygon_test_helpers.h"

namespace lagr::sim {
namespace {

Polygon Poly(std::initializer_list<std::pair<double, double>> pts) {
  Polygon p;
  for (auto [x, y] : pts) p.vertices_m.emplace_back(x, y);
  return p;
}

std::string PointList(const Polygon& p) {
  std::string s;
  for (const Eigen::Vector2d& v : p.vertices_m) s += fmt::format("({}, {}) ", v.x(), v.y());
  return s;
}

// An L shape (concave): the unit-2 square minus its upper-right quarter.
Polygon LShape() { return Poly({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}); }

TEST(PolygonTest, AreaOfSquareAndSignFollowsWinding) {
  const Polygon ccw = Poly({{0, 0}, {3, 0}, {3, 2}, {0, 2}});
  const Polygon cw = Poly({{0, 0}, {0, 2}, {3, 2}, {3, 0}});
  EXPECT_DOUBLE_EQ(SignedArea(ccw), 6.0);
  EXPECT_DOUBLE_EQ(SignedArea(cw), -6.0);
  EXPECT_DOUBLE_EQ(PolygonArea(cw), 6.0);
  EXPECT_DOUBLE_EQ(PolygonArea(LShape()), 3.0);
}

TEST(PolygonTest, PointInConcavePolygon) {
  const Polygon l = LShape();
  EXPECT_TRUE(PointInPolygon(l, {0.5, 0.5}));
  EXPECT_TRUE(PointInPolygon(l, {1.5, 0.5}));
  EXPECT_TRUE(PointInPolygon(l, {0.5, 1.5}));
  EXPECT_FALSE(PointInPolygon(l, {1.5, 1.5})) << "the notch of the L is outside";
  EXPECT_FALSE(PointInPolygon(l, {-0.1, 0.5}));
  EXPECT_FALSE(PointInPolygon(l, {2.5, 0.5}));
}

TEST(PolygonTest, DistancesToBoundaryAndPolygon) {
  const Polygon l = LShape();
  EXPECT_NEAR(DistanceToBoundary(l, {0.5, 0.5}), 0.5, 1e-12);
  EXPECT_NEAR(DistanceToBoundary(l, {1.5, 1.5}), 0.5, 1e-12);
  EXPECT_NEAR(DistanceToPolygon(l, {0.5, 0.5}), 0.0, 1e-12);
  EXPECT_NEAR(DistanceToPolygon(l, {0.5, 3.0}), 1.0, 1e-12);
  EXPECT_NEAR(DistanceToPolygon(l, {3.0, 4.0}), std::hypot(2.0, 2.0), 1e-12) << "nearest is the corner (1, 2)";
  EXPECT_NEAR(DistanceToSegment({0, 1}, {-1, 0}, {1, 0}), 1.0, 1e-12);
  EXPECT_NEAR(DistanceToSegment({3, 0}, {-1, 0}, {1, 0}), 2.0, 1e-12);
}

TEST(PolygonTest, SegmentIntersectionCrossingTouchingAndDisjoint) {
  EXPECT_TRUE(SegmentsIntersect({0, 0}, {2, 2}, {0, 2}, {2, 0}));
  EXPECT_TRUE(SegmentsIntersect({0, 0}, {2, 0}, {1, 0}, {1, 5})) << "T-junction touches";
  EXPECT_TRUE(SegmentsIntersect({0, 0}, {2, 0}, {1, 0}, {3, 0})) << "collinear overlap";
  EXPECT_FALSE(SegmentsIntersect({0, 0}, {2, 0}, {3, 0}, {4, 0})) << "collinear, apart";
  EXPECT_FALSE(SegmentsIntersect({0, 0}, {2, 0}, {0, 1}, {2, 1})) << "parallel";
  EXPECT_FALSE(SegmentsIntersect({0, 0}, {1, 1}, {2, 0}, {1.6, 0.5}));
}

TEST(PolygonTest, SelfIntersectionDetectsBowtieAndFoldButNotSimplePolygons) {
  EXPECT_FALSE(IsSelfIntersecting(LShape()));
  EXPECT_FALSE(IsSelfIntersecting(Poly({{0, 0}, {1, 0}, {0, 1}})));
  const SelfIntersection bowtie = FindSelfIntersection(Poly({{0, 0}, {2, 2}, {2, 0}, {0, 2}}));
  EXPECT_TRUE(bowtie.found);
  EXPECT_EQ(bowtie.edge_a, 0);
  EXPECT_EQ(bowtie.edge_b, 2);
  EXPECT_TRUE(IsSelfIntersecting(Poly({{0, 0}, {2, 0}, {1, 0}, {1, 1}}))) << "edge folds back on itself";
  EXPECT_TRUE(IsSelfIntersecting(Poly({{0, 0}, {4, 0}, {4, 4}, {2, 0.0}, {0, 4}}))) << "vertex touches an edge";
}

TEST(PolygonTest, OrientedRectangleCornersAndArea) {
  const Polygon r = OrientedRectangle({1, 2}, std::numbers::pi / 2, 4.0, 0.1);
  ASSERT_EQ(r.vertices_m.size(), 4u);
  EXPECT_NEAR(PolygonArea(r), 0.4, 1e-12);
  EXPECT_GT(SignedArea(r), 0.0) << "corners are counter-clockwise";
  const Box2 box = BoundingBox(r);
  EXPECT_NEAR(box.min_m.x(), 0.95, 1e-12);
  EXPECT_NEAR(box.max_m.x(), 1.05, 1e-12);
  EXPECT_NEAR(box.min_m.y(), 0.0, 1e-12);
  EXPECT_NEAR(box.max_m.y(), 4.0, 1e-12);
}

TEST(PolygonTest, ThinRotatedPanelOverlapsOnlyTheCellsItCrosses) {
  // A 5 cm thick fence panel along the diagonal y = x.
  const Polygon panel = OrientedRectangle({1, 1}, std::numbers::pi / 4, 2.0 * std::sqrt(2.0), 0.05);
  auto cell = [](double x0, double y0) { return Box2{{x0, y0}, {x0 + 0.2, y0 + 0.2}}; };
  EXPECT_TRUE(ConvexOverlapsBox(panel, cell(1.0, 1.0))) << "cell on the diagonal";
  EXPECT_TRUE(ConvexOverlapsBox(panel, cell(0.4, 0.4)));
  EXPECT_FALSE(ConvexOverlapsBox(panel, cell(1.0, 0.6))) << "cell beside the diagonal";
  EXPECT_FALSE(ConvexOverlapsBox(panel, cell(3.0, 3.0))) << "beyond the end";
}

// ---- the sweep against the definition, and at the largest allowed size --------

// The definition FindSelfIntersection implements, for edges i < j: adjacent
// edges meet when they fold back collinearly, others when they share a point.
bool EdgesMeet(const Polygon& polygon, int i, int j) {
  const auto& v = polygon.vertices_m;
  const int n = static_cast<int>(v.size());
  const Eigen::Vector2d &a = v[i], &b = v[(i + 1) % n], &c = v[j], &d = v[(j + 1) % n];
  if (j == i + 1 || (i == 0 && j == n - 1)) {
    const Eigen::Vector2d& shared = j == i + 1 ? b : a;
    const Eigen::Vector2d& far_a = j == i + 1 ? a : b;
    const Eigen::Vector2d& far_b = j == i + 1 ? d : c;
    const double cross = (far_a - shared).x() * (far_b - shared).y() - (far_a - shared).y() * (far_b - shared).x();
    return cross == 0.0 && (far_a - shared).dot(far_b - shared) > 0.0;
  }
  return SegmentsIntersect(a, b, c, d);
}

// Every pair, O(n^2): the oracle for the sweep.
bool AnyPairMeets(const Polygon& polygon) {
  const int n = static_cast<int>(polygon.vertices_m.size());
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      if (EdgesMeet(polygon, i, j)) return true;
  return false;
}

// The pair the sweep reports must be one that meets.
bool PairMeets(const Polygon& polygon, const SelfIntersection& s) {
  const int n = static_cast<int>(polygon.vertices_m.size());
  return s.edge_a >= 0 && s.edge_a < s.edge_b && s.edge_b < n && EdgesMeet(polygon, s.edge_a, s.edge_b);
}

TEST(PolygonTest, SweepAgreesWithEveryPairOnSmallPolygonsFullOfDegeneracies) {
  // Points on a small integer grid: shared vertices, collinear and vertical
  // edges, T-junctions and overlaps at every turn.
  std::mt19937 rng(7);
  int simple = 0, intersecting = 0;
  for (int trial = 0; trial < 40000; ++trial) {
    const int n = 3 + static_cast<int>(rng() % (trial % 2 == 0 ? 7 : 30));
    const int grid = 2 + static_cast<int>(rng() % (trial % 2 == 0 ? 4 : 12));
    Polygon p;
    for (int k = 0; k < n; ++k) {
      const unsigned x = rng() % grid;
      p.vertices_m.emplace_back(x, rng() % grid);
    }
    bool repeated = false;
    for (int k = 0; k < n; ++k) repeated |= p.vertices_m[k] == p.vertices_m[(k + 1) % n];
    const SelfIntersection sweep = FindSelfIntersection(p);
    if (repeated) {
      ASSERT_TRUE(sweep.found) << "trial " << trial << ": a repeated point";
      continue;
    }
    ASSERT_EQ(sweep.found, AnyPairMeets(p)) << "trial " << trial << ", " << PointList(p);
    if (sweep.found) {
      ASSERT_TRUE(PairMeets(p, sweep)) << "trial " << trial << ": edges " << sweep.edge_a << ", " << sweep.edge_b
                                       << " of " << PointList(p);
    }
    (sweep.found ? intersecting : simple)++;
  }
  EXPECT_GT(simple, 2000) << "the trials must include simple polygons";
  EXPECT_GT(intersecting, 2000);
}

TEST(PolygonTest, SweepAgreesWithEveryPairOnStarShapedPolygonsWithOneVertexMoved) {
  // Star-shaped (simple) polygons of random points sorted by angle, then one
  // vertex moved at random: about half stay simple.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int simple = 0, intersecting = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const int n = 4 + static_cast<int>(rng() % 60);
    std::vector<std::pair<double, Eigen::Vector2d>> by_angle;
    for (int k = 0; k < n; ++k) {
      const double x = u(rng);
      const Eigen::Vector2d q(x, u(rng));
      by_angle.emplace_back(std::atan2(q.y(), q.x()), q);
    }
    std::sort(by_angle.begin(), by_angle.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    Polygon p;
    for (const auto& [angle, q] : by_angle) p.vertices_m.push_back(q);
    if (trial % 2 == 1) {
      const int k = static_cast<int>(rng() % n);
      const double x = u(rng);
      p.vertices_m[k] = Eigen::Vector2d(x, u(rng));
    }
    const SelfIntersection sweep = FindSelfIntersection(p);
    ASSERT_EQ(sweep.found, AnyPairMeets(p)) << "trial " << trial << ", " << PointList(p);
    if (sweep.found) {
      ASSERT_TRUE(PairMeets(p, sweep)) << "trial " << trial;
    }
    (sweep.found ? intersecting : simple)++;
  }
  EXPECT_GT(simple, 1000);
  EXPECT_GT(intersecting, 500);
}

TEST(PolygonTest, SweepIsRightOnPolygonsOfTheLargestAllowedSize) {
  // Ten times sim::WorldLimits::kPolygonPoints.
  constexpr int kPoints = 100000;
  const Polygon simple = testing::WavyCircle(kPoints, 40.0);
  EXPECT_FALSE(FindSelfIntersection(simple).found);

  // Two neighbouring vertices swapped: edges k - 1 and k + 1 now cross, and
  // nothing else does.
  for (const int k : {1, kPoints / 3, kPoints - 3}) {
    Polygon bowtie = simple;
    std::swap(bowtie.vertices_m[k], bowtie.vertices_m[k + 1]);
    const SelfIntersection s = FindSelfIntersection(bowtie);
    EXPECT_TRUE(s.found) << "vertices " << k << " and " << k + 1 << " swapped";
    EXPECT_EQ(s.edge_a, k - 1);
    EXPECT_EQ(s.edge_b, k + 1);
  }
  // One vertex put exactly on an edge across the polygon: a touch, then crossings.
  Polygon touch = simple;
  touch.vertices_m[0] = 0.5 * (simple.vertices_m[kPoints / 2] + simple.vertices_m[kPoints / 2 + 1]);
  const SelfIntersection t = FindSelfIntersection(touch);
  ASSERT_TRUE(t.found);
  EXPECT_TRUE(PairMeets(touch, t)) << "edges " << t.edge_a << " and " << t.edge_b;
  // A vertex repeated.
  Polygon repeated = simple;
  repeated.vertices_m[500] = repeated.vertices_m[501];
  const SelfIntersection r = FindSelfIntersection(repeated);
  EXPECT_TRUE(r.found);
  EXPECT_EQ(r.edge_a, 500);
  EXPECT_EQ(r.edge_b, 501);
}

// ---- the band index answers as PointInPolygon does -----------------------------

void ExpectIndexAgrees(const Polygon& polygon, const std::vector<Eigen::Vector2d>& points, const char* what) {
  const PolygonIndex index(polygon);
  int inside = 0;
  for (const Eigen::Vector2d& p : points) {
    const bool expected = PointInPolygon(polygon, p);
    ASSERT_EQ(index.Contains(p), expected) << what << ": (" << p.x() << ", " << p.y() << ")";
    inside += expected;
  }
  EXPECT_GT(inside, 0) << what;
  EXPECT_LT(inside, static_cast<int>(points.size())) << what;
}

std::vector<Eigen::Vector2d> RandomPoints(const Polygon& polygon, int count, uint32_t seed) {
  const Box2 box = BoundingBox(polygon);
  const Eigen::Vector2d pad = 0.1 * (box.max_m - box.min_m);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(box.min_m.x() - pad.x(), box.max_m.x() + pad.x());
  std::uniform_real_distribution<double> uy(box.min_m.y() - pad.y(), box.max_m.y() + pad.y());
  std::vector<Eigen::Vector2d> points;
  for (int k = 0; k < count; ++k) {
    const double x = ux(rng);
    points.emplace_back(x, uy(rng));
  }
  // And every vertex, and points level with every vertex: the ties of the crossing rule.
  for (size_t k = 0; k < polygon.vertices_m.size(); k += 1 + polygon.vertices_m.size() / 2000) {
    const Eigen::Vector2d& v = polygon.vertices_m[k];
    points.push_back(v);
    points.emplace_back(v.x() - 1e-3, v.y());
    points.emplace_back(box.min_m.x() - 1.0, v.y());
  }
  return points;
}

TEST(PolygonIndexTest, AgreesWithPointInPolygonOnSmallLargeAndLongEdgedPolygons) {
  ExpectIndexAgrees(LShape(), RandomPoints(LShape(), 20000, 1), "L shape");
  const Polygon wavy = testing::WavyCircle(10000, 40.0, {3.0, -2.0});
  ExpectIndexAgrees(wavy, RandomPoints(wavy, 20000, 2), "wavy circle of 10000 points");
  // A comb of 2000 teeth each the full height: every edge spans every band, so
  // the index must fall back to few bands and still agree.
  Polygon comb;
  for (int t = 0; t < 2000; ++t) {
    comb.vertices_m.emplace_back(2.0 * t, 0.0);
    comb.vertices_m.emplace_back(2.0 * t, 100.0);
    comb.vertices_m.emplace_back(2.0 * t + 1.0, 100.0);
    comb.vertices_m.emplace_back(2.0 * t + 1.0, 1.0);
  }
  comb.vertices_m.emplace_back(4000.0, 1.0);
  comb.vertices_m.emplace_back(4000.0, -1.0);
  comb.vertices_m.emplace_back(0.0, -1.0);
  ASSERT_FALSE(FindSelfIntersection(comb).found);
  const PolygonIndex comb_index(comb);
  EXPECT_LT(comb_index.band_count(), 64) << "tall edges listed in every band would need " << comb.vertices_m.size()
                                         << " x bands entries";
  ExpectIndexAgrees(comb, RandomPoints(comb, 20000, 3), "comb");
  EXPECT_FALSE(PolygonIndex(Polygon{}).Contains({0, 0}));
}

}  // namespace
}  // namespace lagr::sim
