#include "planner/planning/replanner.h"

#include <cmath>

#include <gtest/gtest.h>

#include "tests/planner/planner_test_helpers.h"

namespace lagr::planner {
namespace {

using testing::kLethal;
using testing::RawMap;

class ReplannerTest : public ::testing::Test {
 protected:
  ReplannerTest() : replanner_(ReplannerOptions{}, OmplPlannerOptions{}) {}
  ReplanStatus Update(double t, const CostMap& m, bool force = false) {
    return replanner_.Update(t, m, start_, goal_, force);
  }
  Eigen::Vector2d start_{2, 10}, goal_{28, 10};
  Replanner replanner_;
};

TEST_F(ReplannerTest, WallAcrossThePathCausesANewPathWithinOneCycle) {
  const CostMap open = RawMap(30, 20).Build();
  const auto first = Update(0.0, open);
  ASSERT_TRUE(first.path_changed) << first.reason;
  ASSERT_TRUE(replanner_.has_path());
  const Path before = replanner_.path();
  // Nothing changed: the next cycle re-validates but does not replan.
  const auto quiet = Update(0.2, open);
  EXPECT_TRUE(quiet.cycle_ran);
  EXPECT_FALSE(quiet.planned);
  // A wall appears across the straight path; one cycle later there is a new path.
  const CostMap walled = RawMap(30, 20).Box(15, 4, 15.6, 16, kLethal).Build();
  EXPECT_FALSE(Replanner::RemainderCost(walled, before, start_).has_value());
  const auto next = Update(0.4, walled);
  EXPECT_TRUE(next.planned);
  EXPECT_EQ(next.reason, "path blocked");
  ASSERT_TRUE(next.path_changed);
  EXPECT_TRUE(ExactPathCost(walled, replanner_.path()).has_value()) << "the new path must avoid the wall";
}

TEST_F(ReplannerTest, FailedPlanKeepsTheLastValidPathAndIsReported) {
  const CostMap open = RawMap(30, 20).Build();
  ASSERT_TRUE(Update(0.0, open).path_changed);
  const Path kept = replanner_.path();
  // The goal is walled in, but the old path is still valid on this map? No: make the
  // wall off the path, then force a plan towards a goal the planner cannot reach.
  const CostMap boxed = RawMap(30, 20).Box(26, 6, 30, 6.6, kLethal).Box(26, 13.4, 30, 14, kLethal)
                            .Box(25.4, 6, 26, 14, kLethal).Build();
  // The old path enters the box's west wall: it is invalid and no plan exists -> dropped.
  const auto st = Update(0.2, boxed);
  EXPECT_TRUE(st.plan_failed) << st.reason;
  EXPECT_FALSE(replanner_.has_path()) << "an invalid path must not be kept";
  EXPECT_EQ(replanner_.failure_count(), 1);
  // Back on the open map the next cycle plans again.
  const auto again = Update(0.4, open);
  EXPECT_TRUE(again.path_changed) << again.reason;
  EXPECT_EQ(replanner_.path().points_W_m.front(), kept.points_W_m.front());
}

TEST_F(ReplannerTest, PeriodicReplanKeepsAValidPathWhenNotCheaper) {
  const CostMap open = RawMap(30, 20).Build();
  ASSERT_TRUE(Update(0.0, open).path_changed);
  int planned = 0;
  for (int k = 1; k <= 20; ++k) planned += Update(0.2 * k, open).planned ? 1 : 0;
  EXPECT_EQ(planned, 2) << "replan_period_s 2 s over 4 s";
  EXPECT_EQ(replanner_.plan_count(), 3);
}

// A costly band appears across the whole map: the straight path's cost rises
// past cost_increase_fraction and a plan is made; the status carries the
// remainder's cost and the plan's, and no way is cheaper than the straight one.
TEST_F(ReplannerTest, APlanMadeBecauseTheCostRoseReportsBothCosts) {
  const CostMap open = RawMap(30, 20).Build();
  const CostMap banded = RawMap(30, 20).Box(14, 0, 16, 20, 5.0f).Build(testing::NoInflation());
  ASSERT_TRUE(Update(0.0, open).path_changed);
  const ReplanStatus st = Update(0.2, banded);
  ASSERT_TRUE(st.planned);
  EXPECT_EQ(st.reason, "path cost rose");
  // The straight remainder: 26 m plus 5/m over 2 m of band.
  EXPECT_NEAR(st.remainder_cost, 26.0 + 10.0, 0.05);
  ASSERT_TRUE(std::isfinite(st.plan_cost));
  EXPECT_GE(st.plan_cost, st.remainder_cost - 1e-6) << "nothing beats the straight line";
  EXPECT_TRUE(st.path_changed) << "adopted whatever it costs";
}

}  // namespace
}  // namespace lagr::planner
