#include "planner/planning/cost_map.h"

#include <cmath>

#include <gtest/gtest.h>

#include "planner/planning/path.h"
#include "tests/planner/planner_test_helpers.h"

namespace lagr::planner {
namespace {

using testing::kLethal;
using testing::NoInflation;
using testing::RawMap;

TEST(CostMapTest, SegmentCostIsLengthPlusIntegralOfCellCost) {
  // 10 m x 2 m, cost 2 per metre in x in [4, 6].
  const CostMap m = RawMap(10, 2).Box(4, 0, 6, 2, 2.0f).Build(NoInflation());
  const auto c = m.SegmentCost({0.5, 1.0}, {9.5, 1.0});
  ASSERT_TRUE(c.has_value());
  EXPECT_NEAR(*c, 9.0 + 2.0 * 2.0, 1e-9);
  // A diagonal crossing the costly band: length in the band is 2 / cos(45 deg).
  const auto d = m.SegmentCost({3.0, 0.1}, {7.0, 1.9});
  ASSERT_TRUE(d.has_value());
  const double band = 2.0 * std::hypot(4.0, 1.8) / 4.0;
  EXPECT_NEAR(*d, std::hypot(4.0, 1.8) + 2.0 * band, 1e-9);
}

TEST(CostMapTest, SegmentThroughOneLethalCellIsInvalidAtAnyLength) {
  RawMap raw(20, 4);
  raw.cost[raw.geometry.Flat(50, 10)] = kLethal;  // one 0.2 m cell at (10.0..10.2, 2.0..2.2)
  const CostMap m = raw.Build(NoInflation());
  EXPECT_FALSE(m.SegmentCost({0.1, 2.1}, {19.9, 2.1}).has_value());
  // Clipping the cell's corner by 1 cm is still a collision.
  EXPECT_FALSE(m.SegmentCost({9.0, 1.19}, {11.0, 3.19}).has_value()) << "corner clip missed";
  EXPECT_TRUE(m.SegmentCost({0.1, 1.9}, {19.9, 1.9}).has_value());
}

TEST(CostMapTest, InflationByHalfWidthKeepsAnOpeningWiderThanTheVehicle) {
  // A wall at x in [5, 5.4] with a 1.0 m gap in y in [2, 3] (0.7 m vehicle).
  RawMap raw(10, 5);
  raw.Box(5.0, 0.0, 5.4, 1.99, kLethal).Box(5.0, 3.01, 5.4, 5.0, kLethal);
  const CostMap m = raw.Build(CostMapOptions{});
  EXPECT_TRUE(m.SegmentCost({1.0, 2.5}, {9.0, 2.5}).has_value()) << "the gap closed under inflation";
  EXPECT_TRUE(m.IsLethalAt({5.2, 2.1})) << "cells beside the wall must be inflated";
  EXPECT_GT(m.CostAt({5.2, 2.3}), 0.0) << "the gap's edges should cost more than its centre";
  EXPECT_LT(m.CostAt({5.2, 2.5}), m.CostAt({5.2, 2.3}));
}

TEST(CostMapTest, FineSamplingAgreesWithTheExactWalk) {
  const CostMap m = RawMap(10, 10).Box(2, 2, 5, 5, 1.5f).Box(6, 0, 7, 3, 3.0f).Build(NoInflation());
  const Path p{{{0.3, 0.3}, {4.0, 6.0}, {9.7, 1.0}}};
  const auto exact = ExactPathCost(m, p);
  ASSERT_TRUE(exact.has_value());
  const auto sampled = SamplePathCost(m, p, 0.005);
  EXPECT_NEAR(sampled.cost, *exact, 0.01 * *exact) << "exact " << *exact << " sampled " << sampled.cost;
  EXPECT_EQ(sampled.lethal_samples, 0);
}

TEST(CostMapTest, SensedObstaclesGrowIntoProbeCostNotLethal) {
  // A sensed-only wall at x in [5, 5.4] across the whole map.
  RawMap raw(10, 4);
  raw.Box(5.0, 0.0, 5.4, 4.0, 0.0f);
  std::vector<uint8_t> sensed(raw.cost.size(), 0);
  for (int iy = 0; iy < raw.geometry.height; ++iy)
    for (int ix = 25; ix < 27; ++ix) sensed[raw.geometry.Flat(ix, iy)] = 1;
  CostMapOptions o;
  o.probe_cost = 6.0;
  const CostMap m = CostMap::FromRawCosts(raw.geometry, raw.cost, o, {}, sensed);
  EXPECT_EQ(m.lethal_count(), 0);
  EXPECT_NEAR(m.CostAt({5.1, 2.1}), 6.0, 1e-6) << "inside";
  EXPECT_NEAR(m.CostAt({4.9, 2.1}), 6.0, 1e-6) << "within lethal_inflation_m of the wall";
  EXPECT_GT(m.CostAt({4.5, 2.1}), 0.0) << "the decaying inflation cost surrounds it";
  EXPECT_LT(m.CostAt({4.5, 2.1}), 6.0);
  EXPECT_NEAR(m.CostAt({2.1, 2.1}), 0.0, 1e-6);
  // Crossing costs length plus probe_cost over the grown band (x 4.8..5.6)
  // plus the ramps either side (at most inflation_cost over 0.35 m each).
  const auto c = m.SegmentCost({0.1, 2.1}, {9.9, 2.1});
  ASSERT_TRUE(c.has_value());
  EXPECT_GT(*c, 9.8 + 6.0 * 0.8);
  EXPECT_LT(*c, 9.8 + 6.0 * 0.8 + 2.0 * 3.0 * 0.35);
  // The distance to an obstacle counts the sensed cells themselves (centres
  // from x = 5.1), never their inflation, and stops at its limit.
  EXPECT_NEAR(m.ObstacleDistanceWithin({4.3, 2.1}, 1.5), 0.8, 1e-9);
  EXPECT_NEAR(m.ObstacleDistanceWithin({4.3, 2.1}, 0.5), 0.5, 1e-12) << "none within the limit";
  EXPECT_NEAR(m.ObstacleDistanceWithin({0.1, 2.1}, 0.5), 0.2, 1e-9) << "the cell beyond the edge counts";
}

// probe_crossing_cost_m: one crossing of the sensed wall costs that much more,
// straight or slanted, whatever the wall's depth; a way beside it costs nothing more.
class CostMapCrossingTest : public ::testing::Test {
 protected:
  // A sensed-only wall `depth_m` deep from x = 5 across the whole map.
  static CostMap WallMap(double depth_m, double crossing_cost_m) {
    const RawMap raw(14, 6);
    std::vector<uint8_t> sensed(raw.cost.size(), 0);
    const GridGeometry& g = raw.geometry;
    for (int iy = 0; iy < g.height; ++iy) {
      for (int ix = 0; ix < g.width; ++ix) {
        const double x_m = g.CenterOf(ix, iy).x();
        if (x_m > 5.0 && x_m < 5.0 + depth_m) sensed[g.Flat(ix, iy)] = 1;
      }
    }
    CostMapOptions o;
    o.probe_cost = 6.0;
    o.probe_crossing_cost_m = crossing_cost_m;
    return CostMap::FromRawCosts(raw.geometry, raw.cost, o, {}, sensed);
  }
  // What the crossing cost adds to the segment a-b.
  static double Added(double depth_m, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    const auto with = WallMap(depth_m, 20.0).SegmentCost(a, b), without = WallMap(depth_m, 0.0).SegmentCost(a, b);
    EXPECT_TRUE(with && without);
    return with && without ? *with - *without : -1.0;
  }
};

TEST_F(CostMapCrossingTest, AStraightCrossingPaysItOnceAndNoMore) {
  EXPECT_NEAR(Added(0.4, {0.1, 3.1}, {13.9, 3.1}), 20.0, 0.5);
}

TEST_F(CostMapCrossingTest, ADeepWallCostsNoMoreToCrossThanAThinOne) {
  EXPECT_NEAR(Added(4.0, {0.1, 3.1}, {13.9, 3.1}), Added(0.4, {0.1, 3.1}, {13.9, 3.1}), 0.5);
}

TEST_F(CostMapCrossingTest, ASlantedCrossingPaysAtLeastIt) {
  const double added = Added(0.4, {0.1, 0.3}, {13.9, 5.9});
  EXPECT_GE(added, 20.0);
  EXPECT_LE(added, 20.0 * 1.5) << "slanted at 22 degrees";
}

TEST_F(CostMapCrossingTest, StoppingInsidePaysHalf) {
  EXPECT_NEAR(Added(4.0, {0.1, 3.1}, {7.1, 3.1}), 10.0, 0.5);
}

TEST_F(CostMapCrossingTest, AWayBesideTheWallPaysNothingMore) {
  EXPECT_NEAR(Added(0.4, {0.1, 3.1}, {3.9, 3.1}), 0.0, 1e-9);
}

}  // namespace
}  // namespace lagr::planner
