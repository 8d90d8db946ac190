#include "planner/world_model/world_model.h"

#include <gtest/gtest.h>

#include "planner/planning/cost_map.h"

namespace lagr::planner {
namespace {

class WorldModelTest : public ::testing::Test {
 protected:
  explicit WorldModelTest(const WorldModelOptions& options = {})
      : wm_(options, GridGeometry::Covering({0, 0}, {10, 10}, 0.0, 0.2)) {}
  float P(double x, double y) const {
    const auto c = wm_.geometry().CellOf({x, y});
    return wm_.ObstacleProbability(c->ix, c->iy).value_or(-1.0f);
  }
  // Whether the cell at (x, y) has any of `flags` (WorldModel::kFeltFlag, ...).
  bool HasFlag(double x, double y, uint8_t flags) const {
    const auto c = wm_.geometry().CellOf({x, y});
    return (wm_.Flags(c->ix, c->iy) & flags) != 0;
  }
  void Observe(double x, double y, float p, EvidenceSource s, int times = 1) {
    for (int i = 0; i < times; ++i) wm_.AddObservation({x, y}, p, s);
  }
  WorldModel wm_;
};

// The world model with infrared_clears_relief false: clear IR rays spare relief cells.
WorldModelOptions SparingRelief() {
  WorldModelOptions o;
  o.infrared_clears_relief = false;
  return o;
}
// Learn mode's probing with every sensed-only obstacle probed at 6 per metre,
// measured ones too (the default until measured ones were priced apart).
CostMapOptions LearnCostMap() {
  CostMapOptions o;
  o.probe_cost = 6.0;
  o.probe_measured = true;
  o.measured_probe_factor = 0.0;
  return o;
}

// The learner's send of one relief cell at (3.5, 5.1): the foot of a face.
TraversabilityEvidence ReliefFootSend() {
  TraversabilityEvidence e;
  e.cell_estimates = true;
  CellEvidence foot{{3.5, 5.1}, 1.0f, EvidenceSource::kStereoGeometry};
  foot.relief = true;
  e.cells = {foot};
  return e;
}
class ReliefSparedTest : public WorldModelTest {
 protected:
  ReliefSparedTest() : WorldModelTest(SparingRelief()) {}
};

TEST_F(WorldModelTest, UnknownUntilObserved) {
  EXPECT_EQ(P(5.1, 5.1), -1.0f);
  Observe(5.1, 5.1, 0.2f, EvidenceSource::kStereoGeometry);
  EXPECT_FLOAT_EQ(P(5.1, 5.1), 0.2f);
}

TEST_F(WorldModelTest, WeightsBySourceNearSourcesAverage) {
  Observe(1.1, 1.1, 0.0f, EvidenceSource::kStereoGeometry);
  Observe(1.1, 1.1, 1.0f, EvidenceSource::kLearnedNear);
  EXPECT_NEAR(P(1.1, 1.1), 0.5f / 1.5f, 1e-6);
}

TEST_F(WorldModelTest, StereoOverridesFarClassification) {
  Observe(1.1, 1.1, 0.0f, EvidenceSource::kStereoGeometry);
  Observe(1.1, 1.1, 1.0f, EvidenceSource::kLearnedFar, 20);
  EXPECT_NEAR(P(1.1, 1.1), 0.0f, 1e-6) << "far classification spoke for a cell stereo has seen";
}

TEST_F(WorldModelTest, FarClassificationAloneRaisesCostButNeverBlocks) {
  Observe(3.1, 3.1, 1.0f, EvidenceSource::kLearnedFar, 50);
  EXPECT_NEAR(P(3.1, 3.1), 0.6f, 1e-6);
  const CostMap m = CostMap::FromWorldModel(wm_, CostMapOptions{});
  const auto c = wm_.geometry().CellOf({3.1, 3.1});
  EXPECT_FALSE(m.IsLethal(c->ix, c->iy));
  Observe(3.1, 3.1, 0.0f, EvidenceSource::kLearnedFar, 150);
  EXPECT_LT(P(3.1, 3.1), 0.35f) << "far evidence fades like near evidence";
}

TEST_F(WorldModelTest, BumperHitDominatesAndDrivingOverSlowlyUndoesIt) {
  Observe(2.1, 2.1, 0.0f, EvidenceSource::kStereoGeometry, 10);
  wm_.MarkHit({2.1, 2.1}, EvidenceSource::kBumper);
  EXPECT_GT(P(2.1, 2.1), 0.75f) << "one hit must make the cell lethal-grade";
  Observe(2.1, 2.1, 0.0f, EvidenceSource::kLearnedFar, 100);
  EXPECT_GE(P(2.1, 2.1), 0.9f) << "far classifications alone must not undo a hit";
  const auto c = wm_.geometry().CellOf({2.1, 2.1});
  EXPECT_EQ(wm_.Flags(c->ix, c->iy), WorldModel::kHitFlag);
  for (int i = 0; i < 3; ++i) wm_.MarkDrivenOver({2.1, 2.1}, 0.0, 1.2, 0.7);
  EXPECT_GE(P(2.1, 2.1), 0.9f) << "a few drives do not clear a hit";
  for (int i = 0; i < 20; ++i) wm_.MarkDrivenOver({2.1, 2.1}, 0.0, 1.2, 0.7);
  EXPECT_LT(P(2.1, 2.1), 0.3f) << "repeatedly driving over it is stronger evidence";
  EXPECT_EQ(wm_.Flags(c->ix, c->iy), WorldModel::kDrivenFlag) << "the hit is cleared by driving over it";
}

// The learner re-sends a cell's cumulative stereo label ratio whenever it
// changes: the latest replaces the earlier ones instead of being averaged
// with them.
TEST_F(WorldModelTest, AStereoEstimateReplacesTheSendersPreviousOne) {
  TraversabilityEvidence e;
  e.cell_estimates = true;
  e.cells = {{{4.1, 4.1}, 0.9f, EvidenceSource::kStereoGeometry}};
  for (int i = 0; i < 5; ++i) wm_.AddEvidence(e);  // the same estimate again changes nothing
  EXPECT_NEAR(P(4.1, 4.1), 0.9f, 1e-6);
  e.cells[0].obstacle_probability = 0.1f;  // seen from close up: the cumulative ratio fell
  wm_.AddEvidence(e);
  EXPECT_NEAR(P(4.1, 4.1), 0.1f, 1e-6) << "five far-off sends must not outweigh the latest";
  const auto c = wm_.geometry().CellOf({4.1, 4.1});
  EXPECT_FLOAT_EQ(wm_.Weight(c->ix, c->iy), 1.0f) << "one estimate, weighing stereo_weight x estimate_weight_scale";
  // A model's traversability (kLearnedNear) is an observation: each send, as
  // the model learns from experience, adds to the cell's evidence.
  e.cells[0] = {{4.1, 4.1}, 0.4f, EvidenceSource::kLearnedNear};
  wm_.AddEvidence(e);
  wm_.AddEvidence(e);
  EXPECT_NEAR(P(4.1, 4.1), (1.0f * 0.1f + 2 * 0.5f * 0.4f) / 2.0f, 1e-6);
  EXPECT_FLOAT_EQ(wm_.Weight(c->ix, c->iy), 2.0f);
}

// Observations (the baseline's stereo frames, the vehicle's own driving) still
// accumulate, and fuse with the estimate by weight.
TEST_F(WorldModelTest, StereoEstimatesFuseWithAccumulatedObservationsByWeight) {
  TraversabilityEvidence e;
  e.cell_estimates = true;
  e.cells = {{{6.1, 6.1}, 1.0f, EvidenceSource::kStereoGeometry}};
  wm_.AddEvidence(e);
  Observe(6.1, 6.1, 0.0f, EvidenceSource::kStereoGeometry, 3);
  EXPECT_NEAR(P(6.1, 6.1), 1.0f / 4.0f, 1e-6);
  wm_.MarkDrivenOver({6.1, 6.1}, 0.0, 1.2, 0.7);
  EXPECT_NEAR(P(6.1, 6.1), 1.0f / 8.0f, 1e-6);
  // Far classifications stay observations in their own layer, silent here.
  e.cells = {{{6.1, 6.1}, 1.0f, EvidenceSource::kLearnedFar}};
  for (int i = 0; i < 10; ++i) wm_.AddEvidence(e);
  EXPECT_NEAR(P(6.1, 6.1), 1.0f / 8.0f, 1e-6);
  // An estimate alone on a cell silences its far layer too.
  e.cells = {{{8.1, 8.1}, 1.0f, EvidenceSource::kLearnedFar}};
  wm_.AddEvidence(e);
  EXPECT_NEAR(P(8.1, 8.1), 0.6f, 1e-6);
  e.cells = {{{8.1, 8.1}, 0.05f, EvidenceSource::kStereoGeometry}};
  wm_.AddEvidence(e);
  EXPECT_NEAR(P(8.1, 8.1), 0.05f, 1e-6);
}

TEST_F(WorldModelTest, FootprintMarksCellsUnderTheRotatedVehicle) {
  const int n = wm_.MarkDrivenOver({5.0, 5.0}, M_PI / 2, 1.2, 0.7);
  EXPECT_NEAR(n, (1.2 / 0.2) * (0.7 / 0.2), 8) << "cells under a 1.2 x 0.7 m footprint";
  EXPECT_FLOAT_EQ(P(5.1, 5.5), 0.0f) << "north of the centre along the heading";
  EXPECT_EQ(P(5.5, 5.1), -1.0f) << "0.5 m east is outside the 0.35 m half width";
}

TEST_F(WorldModelTest, StereoBeyondRangeIsIgnoredAndIrMarksItsReturn) {
  TraversabilityEvidence e;
  e.cells = {{{9.5, 9.5}, 1.0f, EvidenceSource::kStereoGeometry}, {{1.5, 1.5}, 1.0f, EvidenceSource::kStereoGeometry}};
  EXPECT_EQ(wm_.AddEvidence(e, Eigen::Vector2d(0.5, 0.5)), 1) << "the cell 12.7 m away is beyond stereo range";
  wm_.AddInfraredRay({3.0, 3.1}, 0.0, 1.0, 2.0);
  EXPECT_FLOAT_EQ(P(4.0, 3.1), 1.0f);
  EXPECT_FLOAT_EQ(P(3.5, 3.1), 0.0f);
}

// With infrared_clears_relief false, a clear IR ray clears a cell stereo
// called an obstacle (grass the ranger sees through) but leaves a relief cell
// (a face's foot, a ditch: ground below the ray) as it is; a ray ending in a
// relief cell still marks it. As shipped (true) it clears both.
TEST_F(ReliefSparedTest, ClearIrRaysClearGrassButLeaveReliefCells) {
  {
    WorldModel shipped(WorldModelOptions{}, wm_.geometry());
    shipped.AddEvidence(ReliefFootSend());
    for (int k = 0; k < 40; ++k) shipped.AddInfraredRay({3.0, 5.1}, 0.0, 1.0, 1.0);
    const auto c = shipped.geometry().CellOf({3.5, 5.1});
    EXPECT_LT(shipped.ObstacleProbability(c->ix, c->iy).value_or(-1.0f), 0.05f) << "as shipped the rays clear it";
  }
  TraversabilityEvidence e;
  e.cell_estimates = true;  // the learner's cells
  CellEvidence grass{{3.5, 3.1}, 1.0f, EvidenceSource::kStereoGeometry};
  CellEvidence foot{{3.5, 5.1}, 1.0f, EvidenceSource::kStereoGeometry};
  foot.relief = true;
  CellEvidence bank{{3.5, 7.1}, 0.9f, EvidenceSource::kLearnedNear, /*felt=*/false, /*measured=*/true};
  bank.relief = true;
  e.cells = {grass, foot, bank};
  EXPECT_EQ(wm_.AddEvidence(e), 3);
  const auto relief = [&](double x, double y) { return HasFlag(x, y, WorldModel::kReliefFlag); };
  EXPECT_FALSE(relief(3.5, 3.1));
  EXPECT_TRUE(relief(3.5, 5.1));
  EXPECT_TRUE(relief(3.5, 7.1));
  for (int k = 0; k < 40; ++k)
    for (double y : {3.1, 5.1, 7.1}) wm_.AddInfraredRay({3.0, y}, 0.0, 1.0, 1.0);  // clear to 1 m
  EXPECT_LT(P(3.5, 3.1), 0.05f) << "the rays cleared the grass";
  EXPECT_FLOAT_EQ(P(3.5, 5.1), 1.0f) << "the rays passed over the foot of a face";
  EXPECT_FLOAT_EQ(P(3.5, 7.1), 0.9f) << "the rays passed over a bank";
  EXPECT_FLOAT_EQ(P(3.2, 5.1), 0.0f) << "cells the rays cross with no relief are cleared";
  wm_.AddInfraredRay({3.0, 5.1}, 0.0, 0.5, 1.0);
  EXPECT_FLOAT_EQ(P(3.5, 5.1), 1.0f) << "a return in a relief cell still marks it";
}

// The relief mark follows the cell's latest near send: a later send without
// it clears it (and the rays clear the cell again); a send of the same value
// that only changes the mark is no change; far evidence leaves it.
TEST_F(ReliefSparedTest, TheReliefMarkIsSetAndClearedByLaterSends) {
  TraversabilityEvidence e = ReliefFootSend();
  wm_.AddEvidence(e);
  const auto c = wm_.geometry().CellOf({3.5, 5.1});
  ASSERT_TRUE(wm_.ObstacleIsRelief(c->ix, c->iy));
  EXPECT_EQ(wm_.Flags(c->ix, c->iy), WorldModel::kMeasuredFlag | WorldModel::kReliefFlag);

  TraversabilityEvidence far;
  CellEvidence f{{3.5, 5.1}, 0.0f, EvidenceSource::kLearnedFar};
  far.cells = {f};
  wm_.AddEvidence(far);
  EXPECT_TRUE(wm_.ObstacleIsRelief(c->ix, c->iy)) << "far evidence says nothing of the cell's own points";

  const uint64_t revision = wm_.revision();
  e.cells[0].relief = false;
  EXPECT_EQ(wm_.AddEvidence(e), 0) << "the same value: the mark alone is no change";
  EXPECT_EQ(wm_.revision(), revision);
  EXPECT_FALSE(wm_.ObstacleIsRelief(c->ix, c->iy));
  for (int k = 0; k < 40; ++k) wm_.AddInfraredRay({3.0, 5.1}, 0.0, 1.0, 1.0);
  EXPECT_LT(P(3.5, 5.1), 0.05f) << "no longer relief: the rays clear it";

  e.cells[0].relief = true;
  e.cells[0].obstacle_probability = 0.8f;
  EXPECT_EQ(wm_.AddEvidence(e), 1);
  EXPECT_TRUE(wm_.ObstacleIsRelief(c->ix, c->iy));
  TraversabilityEvidence grass;
  grass.cell_estimates = true;
  grass.cells = {{{3.5, 5.1}, 0.9f, EvidenceSource::kLearnedNear}};
  wm_.AddEvidence(grass);
  EXPECT_FALSE(wm_.ObstacleIsRelief(c->ix, c->iy)) << "a model's value without the mark clears it";
}

// probe_relief false: a sensed-only relief obstacle (a face, a drop) is
// lethal; a sensed-only obstacle without the mark is still probed. With
// probe_relief true (as shipped) both are probed.
TEST_F(WorldModelTest, WithoutProbingReliefReliefObstaclesAreLethal) {
  const CostMapOptions learn = LearnCostMap();
  CostMapOptions no_relief = learn;
  no_relief.probe_relief = false;
  TraversabilityEvidence e;
  e.cell_estimates = true;
  CellEvidence bank{{3.1, 3.1}, 1.0f, EvidenceSource::kStereoGeometry};
  bank.relief = true;
  e.cells = {bank, {{7.1, 7.1}, 1.0f, EvidenceSource::kStereoGeometry}};
  wm_.AddEvidence(e);
  const CostMap m = CostMap::FromWorldModel(wm_, learn);
  EXPECT_NEAR(m.CostAt({3.1, 3.1}), 6.0, 1e-6);
  EXPECT_NEAR(m.CostAt({7.1, 7.1}), 6.0, 1e-6);
  const CostMap r = CostMap::FromWorldModel(wm_, no_relief);
  EXPECT_TRUE(r.IsLethalAt({3.1, 3.1})) << "a drop is not probed";
  EXPECT_NEAR(r.CostAt({7.1, 7.1}), 6.0, 1e-6) << "grass still is";
}

TEST_F(WorldModelTest, CostMapUsesLethalThresholdAndOptimisticUnknown) {
  Observe(5.1, 5.1, 0.9f, EvidenceSource::kStereoGeometry);
  Observe(3.1, 3.1, 0.5f, EvidenceSource::kStereoGeometry);
  Observe(7.1, 7.1, 0.1f, EvidenceSource::kStereoGeometry);
  const CostMap m = CostMap::FromWorldModel(wm_, CostMapOptions{});  // free_probability 0 by default
  EXPECT_TRUE(m.IsLethalAt({5.1, 5.1}));
  EXPECT_NEAR(m.CostAt({3.1, 3.1}), 6.0 * 0.5, 1e-6);
  EXPECT_NEAR(m.CostAt({7.1, 7.1}), 6.0 * 0.1, 1e-6);
  EXPECT_NEAR(m.CostAt({8.1, 1.1}), 0.1, 1e-6) << "unknown cells get the optimistic cost";
  CostMapOptions banded;
  banded.free_probability = 0.15;
  const CostMap b = CostMap::FromWorldModel(wm_, banded);
  EXPECT_NEAR(b.CostAt({3.1, 3.1}), 6.0 * (0.5 - 0.15), 1e-6) << "cost_per_probability above free_probability";
  EXPECT_NEAR(b.CostAt({7.1, 7.1}), 0.0, 1e-6) << "ground read through label noise costs nothing";
  EXPECT_LT(b.CostAt({7.1, 7.1}), b.CostAt({8.1, 1.1})) << "known ground must not cost more than unknown";
}

// Learn mode (probe_cost > 0): an obstacle only sensed costs probe_cost and
// can be planned through; a hit or felt model evidence makes it lethal again.
TEST_F(WorldModelTest, SensedObstaclesAreProbedFeltOnesAreLethal) {
  const CostMapOptions learn = LearnCostMap();
  Observe(5.1, 5.1, 1.0f, EvidenceSource::kStereoGeometry);
  TraversabilityEvidence e;
  e.cells = {{{3.1, 3.1}, 0.9f, EvidenceSource::kLearnedNear, /*felt=*/false}};
  wm_.AddEvidence(e);
  {
    const CostMap m = CostMap::FromWorldModel(wm_, learn);
    EXPECT_FALSE(m.IsLethalAt({5.1, 5.1})) << "a stereo-only obstacle is probed in learn mode";
    EXPECT_NEAR(m.CostAt({5.1, 5.1}), 6.0, 1e-6);
    EXPECT_NEAR(m.CostAt({3.1, 3.1}), 6.0, 1e-6) << "an unfelt model's obstacle is probed";
    EXPECT_TRUE(CostMap::FromWorldModel(wm_, CostMapOptions{}).IsLethalAt({5.1, 5.1}))
        << "probe_cost 0 (the baseline) keeps every sensed obstacle lethal";
  }
  wm_.MarkHit({5.1, 5.1}, EvidenceSource::kStall);
  e.cells[0].felt = true;
  const uint64_t before = wm_.revision();
  EXPECT_EQ(wm_.AddEvidence(e), 1) << "only the felt flag changed, and that is a change";
  EXPECT_GT(wm_.revision(), before);
  {
    const CostMap m = CostMap::FromWorldModel(wm_, learn);
    EXPECT_TRUE(m.IsLethalAt({5.1, 5.1})) << "a hit is felt";
    EXPECT_TRUE(m.IsLethalAt({3.1, 3.1})) << "felt model evidence is lethal";
  }
  e.cells[0].felt = false;  // the model's experience now says traversable
  wm_.AddEvidence(e);
  const auto c = wm_.geometry().CellOf({3.1, 3.1});
  EXPECT_FALSE(wm_.ObstacleIsFelt(c->ix, c->iy));
  EXPECT_FALSE(CostMap::FromWorldModel(wm_, learn).IsLethalAt({3.1, 3.1}));
}

// probe_measured false: a sensed-only obstacle stereo measured in its cell (a
// stereo estimate at obstacle odds, or a model's value sent as measured) is
// lethal; one the learner's appearance alone calls an obstacle is still
// probed. A later unmeasured send clears the mark; far evidence leaves it.
TEST_F(WorldModelTest, WithoutProbingMeasuredObstaclesOnlyAppearanceObstaclesAreProbed) {
  const CostMapOptions learn = LearnCostMap();
  CostMapOptions appearance_only = learn;
  appearance_only.probe_measured = false;
  TraversabilityEvidence e;
  e.cells = {{{5.1, 5.1}, 1.0f, EvidenceSource::kStereoGeometry},
             {{3.1, 3.1}, 0.9f, EvidenceSource::kLearnedNear, /*felt=*/false, /*measured=*/true},
             {{7.1, 7.1}, 0.9f, EvidenceSource::kLearnedNear, /*felt=*/false, /*measured=*/false}};
  wm_.AddEvidence(e);
  const auto measured = [&](double x, double y) { return HasFlag(x, y, WorldModel::kMeasuredFlag); };
  EXPECT_TRUE(measured(5.1, 5.1));
  EXPECT_TRUE(measured(3.1, 3.1));
  EXPECT_FALSE(measured(7.1, 7.1));
  {
    const CostMap m = CostMap::FromWorldModel(wm_, learn);
    for (const Eigen::Vector2d& p : {Eigen::Vector2d(5.1, 5.1), Eigen::Vector2d(3.1, 3.1), Eigen::Vector2d(7.1, 7.1)})
      EXPECT_NEAR(m.CostAt(p), 6.0, 1e-6) << "probed with probe_measured, at " << p.transpose();
    const CostMap a = CostMap::FromWorldModel(wm_, appearance_only);
    EXPECT_TRUE(a.IsLethalAt({5.1, 5.1})) << "stereo measured it";
    EXPECT_TRUE(a.IsLethalAt({3.1, 3.1})) << "the model's value over the cell's own obstacle points";
    EXPECT_NEAR(a.CostAt({7.1, 7.1}), 6.0, 1e-6) << "appearance alone: probed";
  }
  TraversabilityEvidence later;
  later.cells = {{{3.1, 3.1}, 0.9f, EvidenceSource::kLearnedNear, /*felt=*/false, /*measured=*/false},
                 {{7.1, 7.1}, 0.9f, EvidenceSource::kLearnedFar, /*felt=*/false, /*measured=*/true}};
  wm_.AddEvidence(later);
  EXPECT_FALSE(measured(3.1, 3.1)) << "its own points now say ground";
  EXPECT_FALSE(measured(7.1, 7.1)) << "far evidence says nothing of a cell's own points";
  EXPECT_NEAR(CostMap::FromWorldModel(wm_, appearance_only).CostAt({3.1, 3.1}), 6.0, 1e-6);
}

// measured_probe_factor: a measured sensed-only obstacle is priced at factor x
// probe_cost instead of lethal; an appearance-only one keeps probe_cost, a
// felt one stays lethal.
TEST_F(WorldModelTest, MeasuredProbeFactorPricesMeasuredObstaclesInsteadOfMakingThemLethal) {
  CostMapOptions priced = LearnCostMap();
  priced.probe_measured = false;
  priced.measured_probe_factor = 10.0;
  TraversabilityEvidence e;
  e.cells = {{{5.1, 5.1}, 1.0f, EvidenceSource::kStereoGeometry},
             {{3.1, 3.1}, 0.9f, EvidenceSource::kLearnedNear, /*felt=*/false, /*measured=*/false},
             {{7.1, 7.1}, 0.9f, EvidenceSource::kLearnedNear, /*felt=*/true, /*measured=*/true}};
  wm_.AddEvidence(e);
  const CostMap m = CostMap::FromWorldModel(wm_, priced);
  EXPECT_FALSE(m.IsLethalAt({5.1, 5.1})) << "measured, priced";
  EXPECT_NEAR(m.CostAt({5.1, 5.1}), 60.0, 1e-4) << "10 x probe_cost";
  EXPECT_NEAR(m.CostAt({3.1, 3.1}), 6.0, 1e-6) << "appearance alone: probe_cost";
  EXPECT_TRUE(m.IsLethalAt({7.1, 7.1})) << "felt stays lethal";
  CostMapOptions lethal = priced;
  lethal.measured_probe_factor = 0.0;
  EXPECT_TRUE(CostMap::FromWorldModel(wm_, lethal).IsLethalAt({5.1, 5.1})) << "factor 0: lethal";
  CostMapOptions misuse = priced;
  misuse.probe_measured = true;
  EXPECT_THROW(misuse.Validate(), std::exception) << "the factor needs probe_measured false";
}

// measured_depth_m: never-observed cells behind a measured face cost what the
// face costs, out to the depth and through unknown cells only; observed
// ground in front keeps its own cost, and 0 leaves unknown cells at unknown_cost.
TEST_F(WorldModelTest, MeasuredDepthPricesTheUnknownBehindAMeasuredFace) {
  CostMapOptions deep = LearnCostMap();
  deep.probe_measured = false;
  deep.measured_probe_factor = 10.0;
  deep.measured_depth_m = 1.0;
  TraversabilityEvidence e;
  for (double y = 3.1; y < 7.0; y += 0.2) {
    e.cells.push_back({{5.1, y}, 1.0f, EvidenceSource::kStereoGeometry});  // the face
    for (double x = 1.1; x < 4.2; x += 0.2) e.cells.push_back({{x, y}, 0.0f, EvidenceSource::kStereoGeometry});
  }
  wm_.AddEvidence(e);
  const CostMap m = CostMap::FromWorldModel(wm_, deep);
  EXPECT_NEAR(m.CostAt({5.9, 5.1}), 60.0, 1e-4) << "0.8 m behind the face, past its inflation: priced";
  EXPECT_NEAR(m.CostAt({6.3, 5.1}), 0.1, 1e-6) << "1.2 m behind: beyond the depth, unknown_cost";
  EXPECT_NEAR(m.CostAt({3.1, 5.1}), 0.0, 1e-6) << "observed ground in front keeps its cost";
  EXPECT_NEAR(m.CostAt({5.9, 8.5}), 0.1, 1e-6) << "1.5 m past the face's end: beyond the depth";
  CostMapOptions off = deep;
  off.measured_depth_m = 0.0;
  EXPECT_NEAR(CostMap::FromWorldModel(wm_, off).CostAt({5.9, 5.1}), 0.1, 1e-6) << "0: off";
  CostMapOptions misuse = deep;
  misuse.measured_probe_factor = 0.0;
  EXPECT_THROW(misuse.Validate(), std::exception) << "the depth extends a priced measured obstacle";
}

// The learner's estimate that a sensed-only obstacle is passable scales the
// probe prices by the odds against it.
TEST_F(WorldModelTest, PassableProbabilityScalesTheProbePricesByTheOdds) {
  CostMapOptions o = LearnCostMap();
  o.probe_crossing_cost_m = 2.0;
  EXPECT_DOUBLE_EQ(o.AtPassableProbability(0.5).probe_cost, o.probe_cost) << "even odds leave the price";
  const CostMapOptions failed = o.AtPassableProbability(1.0 / 3.0);
  EXPECT_NEAR(failed.probe_cost, 2.0 * o.probe_cost, 1e-12) << "odds 2 against";
  EXPECT_NEAR(failed.probe_crossing_cost_m, 4.0, 1e-12);
  EXPECT_NEAR(o.AtPassableProbability(2.0 / 3.0).probe_cost, 0.5 * o.probe_cost, 1e-12) << "odds 2 for";
  EXPECT_THROW(o.AtPassableProbability(0.0), std::invalid_argument);
  EXPECT_THROW(o.AtPassableProbability(1.0), std::invalid_argument);
}

// With measured_depth_felt_only the depth goes on only behind an obstacle the
// vehicle has felt: two measured faces, one of them hit.
TEST_F(WorldModelTest, FeltOnlyDepthPricesTheUnknownBehindAFeltFaceAlone) {
  CostMapOptions o = LearnCostMap();
  o.probe_measured = false;
  o.measured_probe_factor = 10.0;
  o.measured_depth_m = 1.0;
  o.measured_depth_felt_only = true;
  TraversabilityEvidence e;
  for (double y = 0.3; y < 3.8; y += 0.2) {
    e.cells.push_back({{5.1, y}, 1.0f, EvidenceSource::kStereoGeometry});        // a face, to be felt
    e.cells.push_back({{5.1, y + 6.0}, 1.0f, EvidenceSource::kStereoGeometry});  // a face never touched
    for (double x = 1.1; x < 4.2; x += 0.2) {
      e.cells.push_back({{x, y}, 0.0f, EvidenceSource::kStereoGeometry});
      e.cells.push_back({{x, y + 6.0}, 0.0f, EvidenceSource::kStereoGeometry});
    }
  }
  wm_.AddEvidence(e);
  ASSERT_EQ(wm_.MarkFeltAround({5.1, 2.1}, 2.0, o.lethal_probability), 18) << "the whole first face";
  const CostMap m = CostMap::FromWorldModel(wm_, o);
  EXPECT_NEAR(m.CostAt({5.9, 2.1}), 60.0, 1e-4) << "0.8 m behind the felt face: priced";
  EXPECT_NEAR(m.CostAt({5.9, 8.1}), 0.1, 1e-6) << "behind the untouched face: unknown_cost";
  CostMapOptions all = o;
  all.measured_depth_felt_only = false;
  EXPECT_NEAR(CostMap::FromWorldModel(wm_, all).CostAt({5.9, 8.1}), 60.0, 1e-4) << "false: behind every face";
}

// A hit makes the sensed obstacle around it felt, within the radius and only
// where the world model holds an obstacle; ground and far cells stay as they are.
TEST_F(WorldModelTest, FeltAroundAHitFlagsOnlyTheSensedObstacleWithinTheRadius) {
  for (double x = 3.1; x < 7.0; x += 0.2) Observe(x, 5.1, 1.0f, EvidenceSource::kStereoGeometry);  // a wall
  Observe(5.1, 5.5, 0.0f, EvidenceSource::kStereoGeometry);  // ground beside it
  const float before = P(4.3, 5.1);
  const uint64_t revision = wm_.revision();
  const int flagged = wm_.MarkFeltAround({5.1, 5.1}, 1.05, 0.65);
  EXPECT_EQ(flagged, 11) << "the wall's cells whose centres are within 1.05 m: x 4.1 .. 6.1";
  EXPECT_GT(wm_.revision(), revision);
  const auto felt = [&](double x, double y) { return HasFlag(x, y, WorldModel::kHitFlag | WorldModel::kFeltFlag); };
  EXPECT_TRUE(felt(4.1, 5.1));
  EXPECT_TRUE(felt(6.1, 5.1));
  EXPECT_FALSE(felt(3.9, 5.1)) << "beyond the radius";
  EXPECT_FALSE(felt(5.1, 5.5)) << "ground is not made an obstacle";
  EXPECT_FALSE(felt(5.1, 5.9)) << "nor an unobserved cell";
  EXPECT_FLOAT_EQ(P(4.3, 5.1), before) << "the probability is left as it was";
  EXPECT_TRUE(CostMap::FromWorldModel(wm_, [] {
                CostMapOptions o;
                o.probe_cost = 6.0;
                return o;
              }()).IsLethalAt({4.3, 5.1}))
      << "felt, so lethal even where sensed obstacles are probed";
  EXPECT_EQ(wm_.MarkFeltAround({5.1, 5.1}, 1.05, 0.65), 0) << "flagged once";
}

}  // namespace
}  // namespace lagr::planner
