#include "planner/planning/ompl_planner.h"

#include <random>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <ompl/util/RandomNumbers.h>

#include "planner/planning/grid_planner.h"
#include "tests/planner/planner_test_helpers.h"

namespace lagr::planner {
namespace {

using testing::kLethal;
using testing::RawMap;

OmplPlannerOptions Options(const std::string& planner = "bitstar") {
  OmplPlannerOptions o;
  o.planner = planner;
  return o;
}

// Plans and checks the path is valid, with no 5 mm sample in a lethal cell.
PlanResult PlanChecked(const CostMap& m, Eigen::Vector2d a, Eigen::Vector2d b, const OmplPlannerOptions& o) {
  const PlanResult r = OmplPlanner(o).Plan(m, a, b, 0);
  EXPECT_TRUE(r.solved) << r.message;
  if (!r.solved) return r;
  EXPECT_TRUE(ExactPathCost(m, r.path).has_value());
  EXPECT_EQ(SamplePathCost(m, r.path, 0.005).lethal_samples, 0) << "path clips a lethal cell";
  EXPECT_NEAR((r.path.points_W_m.front() - a).norm(), 0.0, 1e-9);
  EXPECT_NEAR((r.path.points_W_m.back() - b).norm(), 0.0, 1e-9);
  return r;
}

TEST(OmplPlannerTest, GoesStraightOnAnEmptyMap) {
  const CostMap m = RawMap(30, 30).Build();
  const PlanResult r = PlanChecked(m, {2, 3}, {27, 25}, Options());
  ASSERT_TRUE(r.solved);
  const double straight = std::hypot(25.0, 22.0);
  EXPECT_NEAR(r.cost, straight, 0.002 * straight);
  EXPECT_LE(r.path.points_W_m.size(), 3u);
}

TEST(OmplPlannerTest, AvoidsLethalBlobs) {
  RawMap raw(40, 40);
  raw.Box(8, 5, 12, 30, kLethal).Box(20, 12, 24, 40, kLethal).Box(28, 0, 31, 25, kLethal);
  const CostMap m = raw.Build();
  for (const char* planner : {"bitstar", "abitstar", "informed_rrtstar", "rrtstar"}) {
    SCOPED_TRACE(planner);
    auto o = Options(planner);
    o.budget_iterations = std::string(planner).find("rrt") != std::string::npos ? 3000 : 5000;
    const PlanResult r = PlanChecked(m, {2, 20}, {38, 20}, o);
    ASSERT_TRUE(r.solved);
    const auto grid = PlanOnGrid(m, {2, 20}, {38, 20});
    ASSERT_TRUE(grid.has_value());
    EXPECT_LT(r.cost, 1.10 * grid->cost) << "cost " << r.cost << " grid " << grid->cost;
  }
}

TEST(OmplPlannerTest, PrefersALongerCheapRouteToAShortExpensiveOne) {
  // The straight line crosses a band costing 8 per metre for 10 m (cost 90 + 20);
  // a 4 m gap at the top makes the detour ~ 2 * hypot(10, 13) = 32.8.
  RawMap raw(20, 24);
  raw.Box(0, 4, 20, 14, 8.0f).Box(16, 4, 20, 14, 0.0f);
  const CostMap m = raw.Build(testing::NoInflation());
  const PlanResult r = PlanChecked(m, {2, 1}, {2, 22}, Options());
  ASSERT_TRUE(r.solved);
  const double straight = *m.SegmentCost({2, 1}, {2, 22});
  EXPECT_LT(r.cost, 0.5 * straight) << "took the expensive band: cost " << r.cost;
  double max_x = 0;
  for (const auto& p : r.path.points_W_m) max_x = std::max(max_x, p.x());
  EXPECT_GT(max_x, 15.5) << "the path should swing through the cheap gap at x > 16";
  // And when the band is cheap, it goes straight through it.
  RawMap cheap(20, 24);
  cheap.Box(0, 4, 20, 14, 0.2f);
  const CostMap mc = cheap.Build(testing::NoInflation());
  const PlanResult rc = PlanChecked(mc, {2, 1}, {2, 22}, Options());
  EXPECT_NEAR(rc.cost, 21.0 + 0.2 * 10.0, 0.05);
}

TEST(OmplPlannerTest, SameSeedGivesAnIdenticalPlanAndAnotherSeedMayDiffer) {
  RawMap raw(40, 40);
  raw.Box(10, 0, 12, 30, kLethal).Box(25, 10, 27, 40, kLethal).Box(14, 14, 22, 22, 3.0f);
  const CostMap m = raw.Build();
  auto o = Options();
  o.refine = false;  // compare OMPL's own output
  const OmplPlanner planner(o);
  const PlanResult a = planner.Plan(m, {2, 2}, {38, 38}, 7);
  const PlanResult b = planner.Plan(m, {2, 2}, {38, 38}, 7);
  ASSERT_TRUE(a.solved && b.solved);
  EXPECT_EQ(a.path, b.path) << "same seed and index must give bit-identical paths";
  EXPECT_EQ(a.cost, b.cost);
  const PlanResult c = planner.Plan(m, {2, 2}, {38, 38}, 8);
  ASSERT_TRUE(c.solved);
  EXPECT_NE(a.path, c.path) << "the plan index should change the samples";
}

// A plan must not depend on what the process did before: OMPL seeds every
// ompl::RNG it makes from one process-wide sequence, so a draw from any of them
// would make a second course in the same process plan differently.
TEST(OmplPlannerTest, PlanDoesNotDependOnOmplsProcessWideRandomState) {
  RawMap raw(40, 40);
  raw.Box(10, 0, 12, 30, kLethal).Box(25, 10, 27, 40, kLethal).Box(14, 14, 22, 22, 3.0f);
  const CostMap m = raw.Build();
  for (const bool refine : {false, true}) {
    auto o = Options();
    o.refine = refine;
    const PlanResult a = OmplPlanner(o).Plan(m, {2, 2}, {38, 38}, 7);
    for (int k = 0; k < 50; ++k) {
      ompl::RNG rng;  // advances the process-wide seed sequence, as other planners' samplers do
      rng.uniform01();
    }
    (void)OmplPlanner(o).Plan(m, {38, 2}, {2, 38}, 3);  // another plan in between
    const PlanResult b = OmplPlanner(o).Plan(m, {2, 2}, {38, 38}, 7);
    ASSERT_TRUE(a.solved && b.solved);
    EXPECT_EQ(a.path, b.path) << "refine " << refine << ": the same plan differed after other OMPL use";
  }
}

// A wood: trunks on a jittered 3 m lattice, grown by the default inflation,
// and a plan from 3.5 m before the goal, the replan that once took minutes:
// BIT* kept asking the informed sampler for a slice of the informed set that
// was empty, and each request ran 100000 rejection tries. The work now stays
// bounded (the count is deterministic, so this is not a timing test).
TEST(OmplPlannerTest, APlanInAWoodStaysWithinItsSamplingBound) {
  RawMap raw(54, 36);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> jitter(-0.6, 0.6), radius(0.15, 0.4);
  for (double x = 6.0; x <= 48.0; x += 3.0)
    for (double y = 3.0; y <= 33.0; y += 3.0) {
      const Eigen::Vector2d c(x + jitter(rng), y + jitter(rng));
      const double r = radius(rng);
      for (int iy = 0; iy < raw.geometry.height; ++iy)
        for (int ix = 0; ix < raw.geometry.width; ++ix)
          if ((raw.geometry.CenterOf(ix, iy) - c).norm() <= r) raw.cost[raw.geometry.Flat(ix, iy)] = kLethal;
    }
  const CostMap m = raw.Build(CostMapOptions{});
  const OmplPlannerOptions o = Options();
  for (const double start_x : {49.0, 2.0}) {
    const PlanResult r = PlanChecked(m, {start_x, 19.5}, {52.5, 19.5}, o);
    EXPECT_LE(r.sample_tries, 1000 * o.budget_iterations / 10)
        << "from x = " << start_x << ": " << r.sample_tries << " rejection tries in " << r.iterations << " iterations";
  }
}

TEST(OmplPlannerTest, LethalStartOrGoalFailsWithAMessage) {
  const CostMap m = RawMap(10, 10).Box(4, 4, 6, 6, kLethal).Build();
  const PlanResult r = OmplPlanner(Options()).Plan(m, {5, 5}, {9, 9});
  EXPECT_FALSE(r.solved);
  EXPECT_THAT(r.message, ::testing::HasSubstr("start"));
}

}  // namespace
}  // namespace lagr::planner
