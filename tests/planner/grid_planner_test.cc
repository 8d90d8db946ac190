#include "planner/planning/grid_planner.h"

#include <gtest/gtest.h>

#include "tests/planner/planner_test_helpers.h"

namespace lagr::planner {
namespace {

using testing::kLethal;
using testing::NoInflation;
using testing::RawMap;

TEST(GridPlannerTest, EmptyMapCostIsTheOctileLength) {
  const CostMap m = RawMap(20, 20).Build(NoInflation());
  const auto plan = PlanOnGrid(m, {1.1, 1.1}, {15.1, 8.1});
  ASSERT_TRUE(plan.has_value());
  // 70 x 35 cells: 35 diagonal + 35 straight moves of 0.2 m.
  EXPECT_NEAR(plan->cost, 0.2 * (35 * std::sqrt(2.0) + 35), 1e-9);
}

TEST(GridPlannerTest, GoesAroundAWallAndNeverEntersLethal) {
  const CostMap m = RawMap(20, 20).Box(9.5, 0, 10.5, 16, kLethal).Build(CostMapOptions{});
  const auto plan = PlanOnGrid(m, {2, 2}, {18, 2});
  ASSERT_TRUE(plan.has_value());
  EXPECT_TRUE(ExactPathCost(m, plan->path).has_value());
  EXPECT_EQ(SamplePathCost(m, plan->path, 0.005).lethal_samples, 0);
  EXPECT_GT(plan->cost, 2 * 14.0) << "must climb over the wall's end at y = 16";
}

TEST(GridPlannerTest, BlockedGoalGivesNoPath) {
  const CostMap m = RawMap(20, 20).Box(9.5, 0, 10.5, 20, kLethal).Build(NoInflation());
  EXPECT_FALSE(PlanOnGrid(m, {2, 2}, {18, 2}).has_value());
}

}  // namespace
}  // namespace lagr::planner
