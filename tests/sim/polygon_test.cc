#include "sim/world/polygon.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace lagr::sim {
namespace {

Polygon Poly(std::initializer_list<std::pair<double, double>> pts) {
  Polygon p;
  for (auto [x, y] : pts) p.vertices_m.emplace_back(x, y);
  return p;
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

}  // namespace
}  // namespace lagr::sim
