#include "perception/learner/traversability_learner.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <span>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/perception/learner_test_helpers.h"
#include "tools/common/byte_codec.h"
#include "tools/common/config_error.h"
#include "tools/common/hash.h"

namespace lagr::perception {
namespace {

using testing::CellFrame;
using testing::StateAt;
using testing::Step;

// A cell well away from the vehicle's footprint and bumper.
const Eigen::Vector2d kCell(6.0, 4.0);

class TraversabilityLearnerTest : public ::testing::Test {
 protected:
  TraversabilityLearner learner_{PerceptionOptions{}, RobotDescription{}};
  const LearnerCell& CellAt(const Eigen::Vector2d& p) { return learner_.grid().at(*learner_.grid().Find(p)); }
  // The evidence sent for the grid cell containing p, if any.
  const CellEvidence* EvidenceAt(const TraversabilityEvidence& e, const Eigen::Vector2d& p) const {
    const CellIndex want = learner_.grid().IndexOf(p);
    for (const CellEvidence& c : e.cells)
      if (learner_.grid().IndexOf(c.position_W_m) == want) return &c;
    return nullptr;
  }
};

TEST_F(TraversabilityLearnerTest, A509PointCellIsNotACandidateAnd510Is) {
  Step(learner_, CellFrame(kCell, 509, 0), StateAt(0.0));
  EXPECT_EQ(learner_.library().models().size(), 0u);
  EXPECT_EQ(CellAt(kCell).acc.points, 509u);
  TraversabilityLearner other{PerceptionOptions{}, RobotDescription{}};
  Step(other, CellFrame(kCell, 510, 0), StateAt(0.0));
  EXPECT_EQ(other.library().models().size(), 1u);
  EXPECT_EQ(other.last_stats().candidates, 1);
}

TEST_F(TraversabilityLearnerTest, ACellNeeds95PercentOfOneLabel) {
  Step(learner_, CellFrame(kCell, 940, 60), StateAt(0.0));  // 94 % ground
  EXPECT_EQ(learner_.library().models().size(), 0u);
  TraversabilityLearner other{PerceptionOptions{}, RobotDescription{}};
  Step(other, CellFrame(kCell, 960, 40), StateAt(0.0));  // 96 %
  ASSERT_EQ(other.library().models().size(), 1u);
  EXPECT_EQ(other.library().models()[0].appearance.obstacle, 40u);
}

TEST_F(TraversabilityLearnerTest, AMatchedCellLinksAndZeroesThenIsMatchedAfresh) {
  Step(learner_, CellFrame(kCell, 600, 0, {70, 120, 50}, 1), StateAt(0.0));
  const LearnerCell& cell = CellAt(kCell);
  ASSERT_GE(cell.model_id, 0);
  const int first = cell.model_id;
  EXPECT_EQ(cell.acc.points, 0u) << "the cell kept its distributions after linking";
  EXPECT_EQ(cell.ground_total, 600u);
  // A few points do not re-match: the link stays.
  Step(learner_, CellFrame(kCell, 100, 0, {200, 200, 200}, 2), StateAt(0.1));
  EXPECT_EQ(CellAt(kCell).model_id, first);
  EXPECT_EQ(CellAt(kCell).acc.points, 100u);
  // When it again reaches the threshold with a new look it moves to a new model.
  Step(learner_, CellFrame(kCell, 500, 0, {200, 200, 200}, 3), StateAt(0.2));
  EXPECT_NE(CellAt(kCell).model_id, first);
  EXPECT_EQ(learner_.library().prime_count(), 2);
  EXPECT_EQ(CellAt(kCell).acc.points, 0u);
}

TEST_F(TraversabilityLearnerTest, OnlyChangedCellsAreOutput) {
  const auto e1 = Step(learner_, CellFrame(kCell, 300, 0), StateAt(0.0));
  const CellEvidence* c = EvidenceAt(e1, kCell);
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->source, EvidenceSource::kStereoGeometry);
  EXPECT_FLOAT_EQ(c->obstacle_probability, 0.0f);
  // The same ground evidence again changes nothing about the cell.
  const auto e2 = Step(learner_, CellFrame(kCell, 100, 0), StateAt(0.1));
  EXPECT_EQ(EvidenceAt(e2, kCell), nullptr);
  // Obstacle points move its ratio: it is sent again.
  const auto e3 = Step(learner_, CellFrame(kCell, 0, 100), StateAt(0.2));
  c = EvidenceAt(e3, kCell);
  ASSERT_NE(c, nullptr);
  EXPECT_NEAR(c->obstacle_probability, 0.2f, 1e-6);
}

TEST_F(TraversabilityLearnerTest, LinkedCellsReportTheirModelsTraversability) {
  const auto e = Step(learner_, CellFrame(kCell, 600, 0), StateAt(0.0));
  const CellEvidence* c = EvidenceAt(e, kCell);
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->source, EvidenceSource::kLearnedNear);
  EXPECT_FLOAT_EQ(c->obstacle_probability, 0.0f);
}

// Appearance against geometry: a cell linked to a ground model (field grass)
// whose own points then say OBSTACLE (a steep face or a drop's lip of the same
// grass: its labels are mixed, so it is no candidate and stays linked) is sent
// with its own geometry's value, not the model's.
TEST_F(TraversabilityLearnerTest, ACellWhoseOwnGeometrySaysObstacleIsNotSentAsItsGroundModel) {
  Step(learner_, CellFrame(kCell, 600, 0, {70, 120, 50}, 1), StateAt(0.0));
  const int model = CellAt(kCell).model_id;
  ASSERT_GE(model, 0);
  // Mostly OBSTACLE points of the same look, never 95 % of one label since the link.
  Step(learner_, CellFrame(kCell, 100, 500, {70, 120, 50}, 2), StateAt(0.1));
  const auto e = Step(learner_, CellFrame(kCell, 0, 400, {70, 120, 50}, 3), StateAt(0.2));
  const LearnerCell& cell = CellAt(kCell);
  EXPECT_EQ(cell.model_id, model) << "the cell should still be linked to the ground model";
  EXPECT_LT(learner_.library().ObstacleProbability(model), 0.5);
  const double own = static_cast<double>(cell.obstacle_total) / (cell.obstacle_total + cell.ground_total);
  const CellEvidence* c = EvidenceAt(e, kCell);
  ASSERT_NE(c, nullptr);
  std::printf("[ seen     ] model %.3f, cell's own labels %u GROUND %u OBSTACLE (%.3f), sent %.3f (%s)\n",
              learner_.library().ObstacleProbability(model), cell.ground_total, cell.obstacle_total, own,
              c->obstacle_probability, c->source == EvidenceSource::kStereoGeometry ? "geometry" : "model");
  EXPECT_EQ(c->source, EvidenceSource::kStereoGeometry);
  EXPECT_NEAR(c->obstacle_probability, 900.0 / 1600.0, 1e-6);
  EXPECT_GE(c->obstacle_probability, PerceptionOptions{}.traversable_below);
  // While its own points were still mostly GROUND it showed the model's value.
  TraversabilityLearner other{PerceptionOptions{}, RobotDescription{}};
  Step(other, CellFrame(kCell, 600, 0, {70, 120, 50}, 1), StateAt(0.0));
  const auto e2 = Step(other, CellFrame(kCell, 100, 400, {70, 120, 50}, 2), StateAt(0.1));  // 400 of 1100
  const CellEvidence* c2 = EvidenceAt(e2, kCell);
  EXPECT_TRUE(c2 == nullptr || c2->source == EvidenceSource::kLearnedNear);
}

// A cell linked to an OBSTACLE-labelled model over its own OBSTACLE points is
// sent the model's value marked measured (stereo saw the obstacle there); a
// ground model's value is not. (The mark rides on the sends the value makes:
// a cell whose own points turn mostly GROUND while its model's value stays is
// not sent again, so the world model keeps the last mark.)
TEST_F(TraversabilityLearnerTest, AModelsValueIsMeasuredWhereTheCellsOwnPointsSayObstacle) {
  const auto e1 = Step(learner_, CellFrame(kCell, 0, 600), StateAt(0.0));
  const CellEvidence* c1 = EvidenceAt(e1, kCell);
  ASSERT_NE(c1, nullptr);
  EXPECT_EQ(c1->source, EvidenceSource::kLearnedNear);
  EXPECT_GE(c1->obstacle_probability, 0.5f);
  EXPECT_TRUE(c1->measured) << "600 of 600 points OBSTACLE";
  const Eigen::Vector2d ground(3.0, 0.0);
  const auto e2 = Step(learner_, CellFrame(ground, 600, 0, {200, 180, 90}, 2), StateAt(0.1));
  const CellEvidence* c2 = EvidenceAt(e2, ground);
  ASSERT_NE(c2, nullptr);
  EXPECT_EQ(c2->source, EvidenceSource::kLearnedNear);
  EXPECT_LT(c2->obstacle_probability, 0.5f);
  EXPECT_FALSE(c2->measured);
}

// A cell whose own OBSTACLE points lie more than d below the ground (a drop's
// bed seen from its lip) is sent relief; one whose obstacle points rise above
// it (grass, a wall) is not. The mark follows the cell's own points: once
// rising points are the majority of its obstacle points it is no longer relief.
TEST_F(TraversabilityLearnerTest, ACellOfPointsBelowTheGroundIsSentAsRelief) {
  auto drop = CellFrame(kCell, 0, 600);
  for (std::size_t i = 0; i < drop.range.points_V.size(); ++i)
    if (drop.range.state[i] == RangeState::kNear) drop.range.points_V[i].z() = -1.0f;
  const auto e1 = Step(learner_, drop, StateAt(0.0));
  ASSERT_GT(learner_.last_labels()[0].Count(PointLabel::kObstacle), 0);
  const CellEvidence* c1 = EvidenceAt(e1, kCell);
  ASSERT_NE(c1, nullptr);
  EXPECT_GE(c1->obstacle_probability, 0.5f);
  EXPECT_TRUE(c1->relief) << "600 of 600 obstacle points below the ground";
  EXPECT_TRUE(c1->measured);
  EXPECT_EQ(CellAt(kCell).relief_total, 600u);

  const Eigen::Vector2d wall(3.0, 0.0);
  const auto e2 = Step(learner_, CellFrame(wall, 0, 600, {200, 180, 90}, 2), StateAt(0.1));
  const CellEvidence* c2 = EvidenceAt(e2, wall);
  ASSERT_NE(c2, nullptr);
  EXPECT_GE(c2->obstacle_probability, 0.5f);
  EXPECT_FALSE(c2->relief) << "obstacle points rising above the ground";

  Step(learner_, CellFrame(kCell, 0, 700), StateAt(0.2));
  EXPECT_EQ(CellAt(kCell).relief_total, 600u);
  const auto value = learner_.ValueOf(CellAt(kCell));
  ASSERT_TRUE(value.has_value());
  EXPECT_FALSE(value->relief) << "600 relief points of 1300 obstacle points";
}

// The relief count is part of the saved state (version 5).
TEST_F(TraversabilityLearnerTest, TheReliefCountRoundTrips) {
  auto drop = CellFrame(kCell, 100, 300);
  for (std::size_t i = 0; i < drop.range.points_V.size(); ++i)
    if (drop.range.points_V[i].z() > 0.5f) drop.range.points_V[i].z() = -1.0f;
  Step(learner_, drop, StateAt(0.0));
  ASSERT_EQ(CellAt(kCell).relief_total, 300u);
  TraversabilityLearner restored{PerceptionOptions{}, RobotDescription{}};
  restored.LoadState(learner_.SaveState());
  EXPECT_EQ(restored.grid().at(*restored.grid().Find(kCell)).relief_total, 300u);
}

// ... but a model labelled OBSTACLE that driving made traversable (tall grass)
// wins over the OBSTACLE labels of its cells: they are the model's own labels,
// which experience overruled.
TEST(TraversabilityLearnerAppearanceTest, AnObstacleModelDrivingMadeTraversableStillWinsOverItsCellsLabels) {
  PerceptionOptions options;
  options.drive_over_model_points = 5000.0;  // one frame of driving outweighs the labels
  TraversabilityLearner learner{options, RobotDescription{}};
  const Eigen::Vector2d ahead(3.0, 0.0);
  Step(learner, CellFrame(ahead, 0, 600), StateAt(0.0));
  Step(learner, CellFrame(kCell, 0, 600, {70, 120, 50}, 1), StateAt(0.1));  // the same look elsewhere
  const int model = learner.grid().at(*learner.grid().Find(kCell)).model_id;
  ASSERT_GE(model, 0);
  ASSERT_EQ(learner.library().Resolve(model), learner.library().Resolve(learner.grid().at(*learner.grid().Find(ahead)).model_id));
  const auto e = Step(learner, CellFrame(kCell, 0, 10, {70, 120, 50}, 2), StateAt(0.2, ahead));  // driving over `ahead`
  EXPECT_LT(learner.library().ObstacleProbability(model), 0.5);
  const CellEvidence* c = nullptr;
  for (const CellEvidence& x : e.cells)
    if (learner.grid().IndexOf(x.position_W_m) == learner.grid().IndexOf(kCell)) c = &x;
  ASSERT_NE(c, nullptr);
  std::printf("[ seen     ] obstacle-labelled model %.3f after driving; its distant cell sent %.3f (%s)\n",
              learner.library().ObstacleProbability(model), c->obstacle_probability,
              c->source == EvidenceSource::kLearnedNear ? "model" : "geometry");
  EXPECT_EQ(c->source, EvidenceSource::kLearnedNear);
  EXPECT_LT(c->obstacle_probability, 0.5f);
}

TEST_F(TraversabilityLearnerTest, DrivingOverCellsMakesThemAndTheirModelsMoreTraversable) {
  // An "obstacle" model (tall-grass-like) learned at the cell ahead of the vehicle.
  const Eigen::Vector2d ahead(3.0, 0.0);
  Step(learner_, CellFrame(ahead, 0, 600), StateAt(0.0));
  const int model = CellAt(ahead).model_id;
  ASSERT_GE(model, 0);
  EXPECT_DOUBLE_EQ(learner_.library().ObstacleProbability(model), 1.0);
  // Now the vehicle stands on it.
  const auto e = Step(learner_, CellFrame(kCell, 10, 0), StateAt(0.1, ahead));
  const CellEvidence* c = EvidenceAt(e, ahead);
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->source, EvidenceSource::kDrivenOver);
  EXPECT_FLOAT_EQ(c->obstacle_probability, 0.0f);
  const Model* m = learner_.library().Find(model);
  EXPECT_DOUBLE_EQ(m->experience_ground, PerceptionOptions{}.drive_over_model_points);
  EXPECT_LT(learner_.library().ObstacleProbability(model), 1.0);
  // Footprint 1.2 x 0.7 m: 6 x 3 or so cell centres, all driven.
  int driven = 0;
  for (const CellEvidence& x : e.cells) driven += x.source == EvidenceSource::kDrivenOver;
  EXPECT_GE(driven, 12);
  EXPECT_LE(driven, 28);
}

TEST_F(TraversabilityLearnerTest, WheelSlipLowersTheTraversabilityOfDrivenCells) {
  VehicleState s = StateAt(0.0);
  s.motor.slip = 1.0;
  const auto e = Step(learner_, CellFrame(kCell, 10, 0), s);
  const CellEvidence* c = EvidenceAt(e, Eigen::Vector2d::Zero());
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->source, EvidenceSource::kDrivenOver);
  EXPECT_NEAR(c->obstacle_probability, PerceptionOptions{}.strain_max_obstacle_probability, 1e-6);
}

TEST_F(TraversabilityLearnerTest, HighMotorCurrentLowersTheTraversabilityOfDrivenCellsProportionally) {
  const PerceptionOptions o;
  VehicleState s = StateAt(0.0);
  // Halfway between the effortless and the full-penalty current.
  s.motor.left_current_a = s.motor.right_current_a = 0.5 * (o.motor_current_threshold_a + o.motor_current_full_a);
  const auto e = Step(learner_, CellFrame(kCell, 10, 0), s);
  const CellEvidence* c = EvidenceAt(e, Eigen::Vector2d::Zero());
  ASSERT_NE(c, nullptr);
  EXPECT_NEAR(c->obstacle_probability, 0.5 * o.strain_max_obstacle_probability, 1e-6);
}

TEST_F(TraversabilityLearnerTest, BothStereoPairsFeedTheSameGridInOneFrame) {
  const auto left = CellFrame(kCell, 300, 0, {70, 120, 50}, 1);
  const auto right = CellFrame(kCell, 300, 0, {70, 120, 50}, 2);
  const CameraView views[] = {{&left.image, &left.range, left.intrinsics},
                              {&right.image, &right.range, right.intrinsics}};
  learner_.ProcessFrame(StateAt(0.0), views);
  EXPECT_EQ(learner_.last_stats().points_binned, 600);
  EXPECT_EQ(learner_.library().models().size(), 1u) << "600 points from two pairs make one candidate";
  EXPECT_EQ(learner_.last_labels().size(), 2u);
  EXPECT_EQ(learner_.last_classifications().size(), 2u);
}

TEST_F(TraversabilityLearnerTest, ABumperHitMakesTheBumperCellAndItsModelLessTraversable) {
  const PerceptionOptions o;
  const Eigen::Vector2d bumper(RobotDescription{}.body.front_x_m() + o.bumper_ahead_m, 0.0);
  Step(learner_, CellFrame(bumper, 600, 0), StateAt(0.0, {-10.0, 0.0}));  // learned from afar
  ASSERT_GE(CellAt(bumper).model_id, 0);
  const int model = CellAt(bumper).model_id;
  EXPECT_DOUBLE_EQ(learner_.library().ObstacleProbability(model), 0.0);
  VehicleState s = StateAt(0.1);
  s.bumper.pressed = true;
  const auto e = Step(learner_, CellFrame(kCell, 10, 0), s);
  const CellEvidence* c = EvidenceAt(e, bumper);
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->source, EvidenceSource::kBumper);
  EXPECT_FLOAT_EQ(c->obstacle_probability, 1.0f);
  EXPECT_DOUBLE_EQ(learner_.library().Find(model)->experience_obstacle, o.bumper_model_points);
  EXPECT_GT(learner_.library().ObstacleProbability(model), 0.7);
  // Held down, the model is not told again.
  s.pose.t_s = 0.2;
  Step(learner_, CellFrame(kCell, 10, 0), s);
  EXPECT_DOUBLE_EQ(learner_.library().Find(model)->experience_obstacle, o.bumper_model_points);
}

TEST_F(TraversabilityLearnerTest, AStallTeachesTheCellAndItsModelAndMarksThemFelt) {
  const Eigen::Vector2d ahead(1.5, 0.0);
  Step(learner_, CellFrame(ahead, 0, 600), StateAt(0.0, {-10.0, 0.0}));  // an obstacle model, sensed from afar
  const int model = CellAt(ahead).model_id;
  ASSERT_GE(model, 0);
  {
    const auto e = Step(learner_, CellFrame(kCell, 10, 0), StateAt(0.1, {-10.0, 0.0}));
    const CellEvidence* c = EvidenceAt(e, ahead);
    if (c) {
      EXPECT_FALSE(c->felt) << "sensed only";
    }
  }
  VehicleState s = StateAt(0.2, {-10.0, 0.0});
  s.felt_hits_W_m = {ahead, ahead + Eigen::Vector2d(0.0, 0.1)};  // one report, two points in one model
  const auto e = Step(learner_, CellFrame(kCell, 10, 0), s);
  const CellEvidence* c = EvidenceAt(e, ahead);
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->source, EvidenceSource::kBumper);
  EXPECT_TRUE(c->felt);
  EXPECT_DOUBLE_EQ(learner_.library().Find(model)->experience_obstacle, PerceptionOptions{}.bumper_model_points)
      << "the model is told once per report";
  EXPECT_TRUE(learner_.library().Find(model)->ExperienceSaysObstacle());
}

TEST_F(TraversabilityLearnerTest, CellsOfABumpedModelAreSentAgainAsFelt) {
  const PerceptionOptions o;
  const Eigen::Vector2d bumper(RobotDescription{}.body.front_x_m() + o.bumper_ahead_m, 0.0);
  Step(learner_, CellFrame(bumper, 0, 600), StateAt(0.0, {-10.0, 0.0}));
  Step(learner_, CellFrame(kCell, 0, 600, {70, 120, 50}), StateAt(0.1, {-10.0, 0.0}));  // same look, far cell
  ASSERT_EQ(learner_.library().Resolve(CellAt(bumper).model_id), learner_.library().Resolve(CellAt(kCell).model_id));
  VehicleState s = StateAt(0.2);
  s.bumper.pressed = true;
  const auto e = Step(learner_, CellFrame({-8.0, -8.0}, 10, 0), s);
  const CellEvidence* far = EvidenceAt(e, kCell);
  ASSERT_NE(far, nullptr) << "a cell of the bumped model must be re-sent";
  EXPECT_EQ(far->source, EvidenceSource::kLearnedNear);
  EXPECT_TRUE(far->felt);
}

TEST_F(TraversabilityLearnerTest, TheOddsThatASensedObstacleIsPassableFollowWhatProbesFound) {
  const PerceptionOptions o;
  const Eigen::Vector2d bumper(RobotDescription{}.body.front_x_m() + o.bumper_ahead_m, 0.0);
  auto e = Step(learner_, CellFrame(bumper, 0, 600), StateAt(0.0, {-10.0, 0.0}));  // an obstacle model
  EXPECT_DOUBLE_EQ(e.sensed_obstacle_passable_probability, 0.5) << "nothing probed yet";
  VehicleState s = StateAt(0.1);
  s.bumper.pressed = true;
  e = Step(learner_, CellFrame(kCell, 10, 0), s);
  EXPECT_DOUBLE_EQ(e.sensed_obstacle_passable_probability, 1.0 / 3.0) << "one obstacle model felt: (0+1)/(1+2)";
  // A second obstacle model, of another look (600 OBSTACLE points), driven
  // over until its experience overturns its labels: one linked cell under the
  // footprint gains drive_over_model_points a frame, so after 600 / 20 = 30
  // frames the model is at 1/2, and traversable below that.
  const Eigen::Vector2d grass(-6.0, -4.0);
  Step(learner_, CellFrame(grass, 0, 600, {150, 150, 40}), StateAt(0.2, {-10.0, 0.0}));
  ASSERT_NE(learner_.library().Resolve(CellAt(grass).model_id), learner_.library().Resolve(CellAt(bumper).model_id));
  const int frames = static_cast<int>(std::lround(600.0 / o.drive_over_model_points));
  for (int k = 0; k < frames; ++k) e = Step(learner_, CellFrame(kCell, 10, 0), StateAt(0.3 + 0.1 * k, grass));
  EXPECT_DOUBLE_EQ(e.sensed_obstacle_passable_probability, 1.0 / 3.0) << "driven, but still an obstacle model";
  e = Step(learner_, CellFrame(kCell, 10, 0), StateAt(0.3 + 0.1 * frames, grass));
  EXPECT_DOUBLE_EQ(e.sensed_obstacle_passable_probability, 0.5) << "one felt, one passable: (1+1)/(2+2)";
}

TEST_F(TraversabilityLearnerTest, ScrollingForgetsCellsLeftBehind) {
  Step(learner_, CellFrame({-15.0, 0.0}, 300, 0), StateAt(0.0));
  EXPECT_EQ(CellAt({-15.0, 0.0}).ground_total, 300u);
  Step(learner_, CellFrame(kCell, 10, 0), StateAt(0.1, {10.0, 0.0}));
  EXPECT_FALSE(learner_.grid().Find({-15.0, 0.0}).has_value());
  Step(learner_, CellFrame(kCell, 10, 0), StateAt(0.2, {0.0, 0.0}));
  EXPECT_EQ(CellAt({-15.0, 0.0}).ground_total, 0u);
}

TEST_F(TraversabilityLearnerTest, ShadowModelPromotionRelabelsLinkedCells) {
  // A ground model with two linked cells, then the same look as obstacle elsewhere.
  const Eigen::Vector2d a(6.0, 4.0), b(6.0, 6.0), c(8.0, 4.0), d(8.0, 6.0);
  Step(learner_, CellFrame(a, 600, 0, {70, 120, 50}, 1), StateAt(0.0));
  const int prime = CellAt(a).model_id;
  ASSERT_GE(prime, 0);
  Step(learner_, CellFrame(c, 0, 520, {70, 120, 50}, 2), StateAt(0.1));
  ASSERT_EQ(learner_.library().models().size(), 2u) << "expected a shadow";
  EXPECT_TRUE(learner_.library().Find(CellAt(c).model_id)->shadow);
  EXPECT_DOUBLE_EQ(learner_.library().ObstacleProbability(CellAt(a).model_id), 0.0);
  const auto e = Step(learner_, CellFrame(d, 0, 520, {70, 120, 50}, 3), StateAt(0.2));  // 1040 > 600
  EXPECT_EQ(learner_.library().prime_count(), 1);
  EXPECT_DOUBLE_EQ(learner_.library().ObstacleProbability(CellAt(a).model_id), 1.0);
  const CellEvidence* ea = EvidenceAt(e, a);
  ASSERT_NE(ea, nullptr) << "cell a's value changed with the promotion and must be re-sent";
  EXPECT_FLOAT_EQ(ea->obstacle_probability, 1.0f);
  (void)b;
}

TEST_F(TraversabilityLearnerTest, SweepRunsEverySweepPeriodOfSimulationTime) {
  Step(learner_, CellFrame(kCell, 10, 0), StateAt(0.0));
  std::vector<double> sweeps_at;
  for (int k = 1; k <= 45; ++k) {
    Step(learner_, CellFrame(kCell, 10, 0), StateAt(0.1 * k));
    if (learner_.last_stats().swept) sweeps_at.push_back(0.1 * k);
  }
  ASSERT_EQ(sweeps_at.size(), 2u);
  EXPECT_NEAR(sweeps_at[0], 2.0, 1e-9);
  EXPECT_NEAR(sweeps_at[1], 4.0, 1e-9);
}

TEST_F(TraversabilityLearnerTest, StateRoundTripsExactlyAndContinuesIdentically) {
  Step(learner_, CellFrame(kCell, 600, 0, {70, 120, 50}, 1), StateAt(0.0));
  Step(learner_, CellFrame({7.0, 3.0}, 0, 700, {150, 60, 40}, 2), StateAt(0.1));
  Step(learner_, CellFrame({5.0, 3.0}, 200, 0, {150, 60, 40}, 3), StateAt(0.2, {0.3, 0.1}, 0.2));
  const std::vector<uint8_t> bytes = learner_.SaveState();
  TraversabilityLearner restored{PerceptionOptions{}, RobotDescription{}};
  restored.LoadState(bytes);
  EXPECT_EQ(restored.SaveState(), bytes);
  const auto next = CellFrame({5.0, 3.0}, 400, 0, {150, 60, 40}, 4);
  const auto e1 = Step(learner_, next, StateAt(0.3));
  const auto e2 = Step(restored, next, StateAt(0.3));
  ASSERT_EQ(e1.cells.size(), e2.cells.size());
  for (std::size_t i = 0; i < e1.cells.size(); ++i) {
    EXPECT_EQ(e1.cells[i].position_W_m, e2.cells[i].position_W_m) << i;
    EXPECT_EQ(e1.cells[i].obstacle_probability, e2.cells[i].obstacle_probability) << i;
    EXPECT_EQ(e1.cells[i].source, e2.cells[i].source) << i;
  }
  EXPECT_EQ(learner_.SaveState(), restored.SaveState());
}

TEST_F(TraversabilityLearnerTest, TruncatedCorruptOrWrongVersionStateIsRejectedClearly) {
  Step(learner_, CellFrame(kCell, 600, 0), StateAt(0.0));
  const std::vector<uint8_t> bytes = learner_.SaveState();
  TraversabilityLearner other{PerceptionOptions{}, RobotDescription{}};
  const auto load_error = [&](std::vector<uint8_t> b) -> std::string {
    try {
      other.LoadState(b);
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "no error";
  };
  using ::testing::HasSubstr;
  EXPECT_THAT(load_error({bytes.begin(), bytes.begin() + bytes.size() / 2}), HasSubstr("learner state: truncated"));
  EXPECT_THAT(load_error({bytes.begin(), bytes.begin() + 5}), HasSubstr("truncated"));
  auto flipped = bytes;
  flipped[bytes.size() / 2] ^= 0x10;
  EXPECT_THAT(load_error(flipped), HasSubstr("checksum"));
  auto version = bytes;
  version[8] = 99;
  EXPECT_THAT(load_error(version), HasSubstr("version 99"));
  auto magic = bytes;
  magic[0] = 'X';
  EXPECT_THAT(load_error(magic), HasSubstr("bad magic"));
  // The failed loads left the learner as it was (empty).
  EXPECT_EQ(other.library().models().size(), 0u);
  PerceptionOptions small;
  small.grid_cells = 101;
  TraversabilityLearner different{small, RobotDescription{}};
  try {
    different.LoadState(bytes);
    ADD_FAILURE() << "a 201-cell state loaded into a 101-cell learner";
  } catch (const ConfigError& e) {
    EXPECT_THAT(std::string(e.what()), HasSubstr("201 x 201"));
  }
}

TEST_F(TraversabilityLearnerTest, EveryTruncationOfAStateIsAConfigErrorNeverACrash) {
  Step(learner_, CellFrame(kCell, 600, 0), StateAt(0.0));
  Step(learner_, CellFrame({7.0, 4.0}, 0, 600, {150, 60, 40}, 2), StateAt(0.1));
  const std::vector<uint8_t> bytes = learner_.SaveState();
  TraversabilityLearner other{PerceptionOptions{}, RobotDescription{}};
  int rejected = 0;
  for (std::size_t n = 0; n < bytes.size(); n += 7) {
    try {
      other.LoadState(std::span<const uint8_t>(bytes.data(), n));
    } catch (const ConfigError&) {
      ++rejected;
    }
  }
  EXPECT_EQ(rejected, static_cast<int>((bytes.size() + 6) / 7));
  EXPECT_EQ(other.library().models().size(), 0u);
  other.LoadState(bytes);
  EXPECT_EQ(other.library().models().size(), learner_.library().models().size());
}

// `lagr course --models`: the models and the probe tally carry to another
// course; the grid (world positions of the course they came from) and the
// clocks (its simulation times) do not.
TEST_F(TraversabilityLearnerTest, LoadModelsTakesTheModelsAndProbesButNotTheGridOrClocks) {
  const PerceptionOptions o;
  const Eigen::Vector2d bumper(RobotDescription{}.body.front_x_m() + o.bumper_ahead_m, 0.0);
  Step(learner_, CellFrame(bumper, 0, 600), StateAt(100.0, {-10.0, 0.0}));  // an obstacle model
  Step(learner_, CellFrame(kCell, 600, 0, {150, 60, 40}, 2), StateAt(100.1));  // a ground model
  VehicleState s = StateAt(100.2);
  s.bumper.pressed = true;  // a failed probe
  const auto e = Step(learner_, CellFrame({-8.0, -8.0}, 10, 0), s);
  ASSERT_DOUBLE_EQ(e.sensed_obstacle_passable_probability, 1.0 / 3.0);
  ASSERT_EQ(learner_.library().prime_count(), 2);

  TraversabilityLearner other{PerceptionOptions{}, RobotDescription{}};
  other.LoadModels(learner_.SaveState());
  ASSERT_EQ(other.library().models().size(), learner_.library().models().size());
  for (std::size_t k = 0; k < other.library().models().size(); ++k) {
    const Model& a = learner_.library().models()[k];
    const Model& b = other.library().models()[k];
    EXPECT_EQ(a.id, b.id);
    EXPECT_EQ(a.associated_points, b.associated_points);
    EXPECT_EQ(a.experience_obstacle, b.experience_obstacle);
  }
  for (std::size_t slot = 0; slot < other.grid().size(); ++slot)
    ASSERT_FALSE(other.grid().slot(slot).has_data()) << "slot " << slot << " came with the models";
  // A frame on the new course, at its own clock's start: the odds carried,
  // no sweep due (a carried sweep clock at 100 s would hold it off for 100 s,
  // a fresh one starts at the first frame).
  const auto first = Step(other, CellFrame({3.0, 3.0}, 10, 0), StateAt(0.0, {50.0, 50.0}));
  EXPECT_DOUBLE_EQ(first.sensed_obstacle_passable_probability, 1.0 / 3.0);
  Step(other, CellFrame({3.0, 3.0}, 10, 0), StateAt(o.sweep_period_s, {50.0, 50.0}));
  EXPECT_TRUE(other.last_stats().swept) << "the sweep clock came from the other course";
}

TEST_F(TraversabilityLearnerTest, LoadModelsAcceptsAnotherGridSizeAndRejectsBadStatesClearly) {
  Step(learner_, CellFrame(kCell, 600, 0), StateAt(0.0));
  const std::vector<uint8_t> bytes = learner_.SaveState();
  PerceptionOptions small;
  small.grid_cells = 101;
  TraversabilityLearner different{small, RobotDescription{}};
  different.LoadModels(bytes);  // the grid is not carried, so its size does not matter
  EXPECT_EQ(different.library().prime_count(), 1);
  auto version = bytes;
  version[8] = 99;
  TraversabilityLearner other{PerceptionOptions{}, RobotDescription{}};
  try {
    other.LoadModels(version);
    ADD_FAILURE() << "a version-99 state loaded";
  } catch (const ConfigError& e) {
    EXPECT_THAT(std::string(e.what()), ::testing::HasSubstr("learner state: version 99"));
  }
  EXPECT_EQ(other.library().models().size(), 0u);
}

// A state whose grid is larger than any memory (a corrupt or hostile file
// with a valid checksum) is refused by LoadState and read by LoadModels,
// and neither allocates the grid it states.
TEST_F(TraversabilityLearnerTest, AStateClaimingAHugeGridIsRefusedWithoutAllocatingIt) {
  Step(learner_, CellFrame(kCell, 600, 0), StateAt(0.0));
  std::vector<uint8_t> bytes = learner_.SaveState();
  constexpr std::size_t kPayload = 8 + 4 + 8;
  constexpr std::size_t kGridSide = kPayload + 1;  // after the texture byte
  int32_t side = 0;
  std::memcpy(&side, bytes.data() + kGridSide, 4);
  ASSERT_EQ(side, PerceptionOptions{}.grid_cells);
  side = 2'147'483'647;  // (2^31 - 1)^2 cells: about 10^20 bytes
  std::memcpy(bytes.data() + kGridSide, &side, 4);
  const uint64_t sum = Fnv1a64::Of(std::span<const uint8_t>(bytes.data() + kPayload, bytes.size() - kPayload - 8));
  std::memcpy(bytes.data() + bytes.size() - 8, &sum, 8);

  TraversabilityLearner other{PerceptionOptions{}, RobotDescription{}};
  try {
    other.LoadState(bytes);
    ADD_FAILURE() << "a 2147483647-cell grid loaded into a 201-cell learner";
  } catch (const ConfigError& e) {
    EXPECT_THAT(std::string(e.what()), ::testing::HasSubstr("2147483647 x 2147483647"));
  }
  other.LoadModels(bytes);  // the grid is not carried
  EXPECT_EQ(other.library().prime_count(), learner_.library().prime_count());
}

TEST_F(TraversabilityLearnerTest, TheRiu2TextureLearnsItsHistogramsAndItsStatesSayWhichTextureTheyHave) {
  PerceptionOptions riu2;
  riu2.texture = TextureFeature::kLbpRiu2Multiscale;
  TraversabilityLearner learner{riu2, RobotDescription{}};
  Step(learner, CellFrame(kCell, 900, 0), StateAt(0.0));
  ASSERT_EQ(learner.library().prime_count(), 1);
  const AppearanceHistograms& a = learner.library().models()[0].appearance;
  for (int r = 0; r < kRiu2Radii; ++r) {
    uint32_t sum = 0;
    for (uint32_t b : a.riu2[r]) sum += b;
    EXPECT_EQ(sum, a.points) << "radius " << r << ": every point has a code";
  }
  const std::vector<uint8_t> bytes = learner.SaveState();
  TraversabilityLearner restored{riu2, RobotDescription{}};
  restored.LoadState(bytes);
  EXPECT_EQ(restored.library().models()[0].appearance.riu2, a.riu2);
  EXPECT_EQ(restored.SaveState(), bytes);
  TraversabilityLearner paper{PerceptionOptions{}, RobotDescription{}};
  try {
    paper.LoadModels(bytes);
    ADD_FAILURE() << "riu2 models loaded into an LBP learner";
  } catch (const ConfigError& e) {
    EXPECT_THAT(std::string(e.what()),
                ::testing::HasSubstr("learned with texture lbp_riu2_multiscale; the options say lbp"));
  }
}

// `learner`'s state in an older format, for a state whose cells hold no relief
// points (so the older bytes mean the same): version 4 is version 5 without
// each cell's relief count (a u32, 19 bytes before the end of the cell's
// record, whose size is the same for every cell); version 3 is version 4
// without the texture byte that opens the payload.
std::vector<uint8_t> OldState(const TraversabilityLearner& learner, uint32_t version) {
  const std::vector<uint8_t> v5 = learner.SaveState();
  std::size_t cells = 0;
  for (std::size_t s = 0; s < learner.grid().size(); ++s) {
    const LearnerCell& c = learner.grid().slot(s);
    EXPECT_EQ(c.relief_total, 0u);
    cells += c.has_data() || !c.acc.empty();
  }
  EXPECT_GT(cells, 0u);
  TraversabilityLearner bare{learner.options(), learner.robot()};
  bare.LoadState(v5);
  bare.ForgetMap();
  const std::size_t record = (v5.size() - bare.SaveState().size()) / cells;  // slot and cell
  constexpr std::size_t kPayload = 8 + 4 + 8;
  const std::size_t end = v5.size() - 8, first_cell = end - cells * record;
  std::vector<uint8_t> payload(v5.begin() + kPayload + (version < 4 ? 1 : 0), v5.begin() + first_cell);
  for (std::size_t at = first_cell; at < end; at += record) {
    payload.insert(payload.end(), v5.begin() + at, v5.begin() + at + record - 19);
    payload.insert(payload.end(), v5.begin() + at + record - 15, v5.begin() + at + record);
  }
  ByteWriter w;
  for (int k = 0; k < 8; ++k) w.Put(v5[k]);
  w.Put<uint32_t>(version);
  w.PutBytes(payload);
  w.Put(Fnv1a64::Of(payload));
  return w.TakeBytes();
}

TEST_F(TraversabilityLearnerTest, AVersion3StateReadsAsThePapersTexture) {
  Step(learner_, CellFrame(kCell, 600, 0), StateAt(0.0));
  const std::vector<uint8_t> v5 = learner_.SaveState();
  ASSERT_EQ(v5[8 + 4 + 8], 0) << "texture lbp";
  const std::vector<uint8_t> v3 = OldState(learner_, 3);
  TraversabilityLearner old{PerceptionOptions{}, RobotDescription{}};
  old.LoadState(v3);
  EXPECT_EQ(old.SaveState(), v5);
  PerceptionOptions riu2;
  riu2.texture = TextureFeature::kLbpRiu2Multiscale;
  TraversabilityLearner other{riu2, RobotDescription{}};
  EXPECT_THROW(other.LoadState(v3), ConfigError) << "a version-3 state has the paper's texture";
}

// A version-4 state (before the relief count) loads, its cells with no relief points.
TEST_F(TraversabilityLearnerTest, AVersion4StateReadsWithoutReliefPoints) {
  Step(learner_, CellFrame(kCell, 600, 0), StateAt(0.0));
  Step(learner_, CellFrame(Eigen::Vector2d(3.0, 0.0), 0, 600, {200, 180, 90}, 2), StateAt(0.1));
  const std::vector<uint8_t> v4 = OldState(learner_, 4);
  ASSERT_EQ(v4[8], 4);
  TraversabilityLearner old{PerceptionOptions{}, RobotDescription{}};
  old.LoadState(v4);
  EXPECT_EQ(old.SaveState(), learner_.SaveState());
}

TEST_F(TraversabilityLearnerTest, ForgetMapClearsEveryCellAndKeepsTheModels) {
  Step(learner_, CellFrame(kCell, 600, 0), StateAt(0.0));
  ASSERT_GE(CellAt(kCell).model_id, 0);
  learner_.ForgetMap();
  for (std::size_t slot = 0; slot < learner_.grid().size(); ++slot)
    ASSERT_FALSE(learner_.grid().slot(slot).has_data()) << "slot " << slot;
  EXPECT_EQ(learner_.library().prime_count(), 1);
  // The same cell seen again is sent again (nothing is remembered as sent).
  const auto e = Step(learner_, CellFrame(kCell, 600, 0), StateAt(0.1));
  const CellEvidence* c = EvidenceAt(e, kCell);
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->source, EvidenceSource::kLearnedNear);
}

// VehicleState::experience = false (learn-no-experience): neither the
// footprint nor the bumper teaches the cells or the models.
TEST_F(TraversabilityLearnerTest, WithoutExperienceDrivingAndTheBumperTeachNothing) {
  const PerceptionOptions o;
  const Eigen::Vector2d bumper(RobotDescription{}.body.front_x_m() + o.bumper_ahead_m, 0.0);
  Step(learner_, CellFrame(bumper, 0, 600), StateAt(0.0, {-10.0, 0.0}));
  const int model = CellAt(bumper).model_id;
  ASSERT_GE(model, 0);
  VehicleState s = StateAt(0.1, {bumper.x(), 0.0});  // standing on the obstacle model's cell ...
  s.bumper.pressed = true;                            // ... and pressing the bumper
  s.felt_hits_W_m = {bumper};
  s.experience = false;
  const auto e = Step(learner_, CellFrame(kCell, 10, 0), s);
  for (const CellEvidence& c : e.cells) {
    EXPECT_NE(c.source, EvidenceSource::kDrivenOver) << c.position_W_m.transpose();
    EXPECT_NE(c.source, EvidenceSource::kBumper) << c.position_W_m.transpose();
  }
  EXPECT_EQ(learner_.library().Find(model)->experience_ground, 0.0);
  EXPECT_EQ(learner_.library().Find(model)->experience_obstacle, 0.0);
  EXPECT_DOUBLE_EQ(e.sensed_obstacle_passable_probability, 0.5) << "no probe counted";
}

TEST_F(TraversabilityLearnerTest, SameInputsGiveBitIdenticalState) {
  TraversabilityLearner other{PerceptionOptions{}, RobotDescription{}};
  for (int k = 0; k < 3; ++k) {
    const auto f = CellFrame({6.0 + k, 4.0}, 600, 0, {70 + 30 * k, 120, 50}, 10 + k);
    Step(learner_, f, StateAt(0.1 * k));
    Step(other, f, StateAt(0.1 * k));
  }
  EXPECT_EQ(learner_.SaveState(), other.SaveState());
}

}  // namespace
}  // namespace lagr::perception

namespace lagr::perception {
namespace {

// End to end on a synthetic scene (no renderer): grass-like ground, a barrier
// of the same red texture near (within stereo) and far (beyond stereo).
TEST(TraversabilityLearnerSceneTest, LearnsGroundAndBarrierAndClassifiesTheFarBarrierAsObstacle) {
  testing::Scene scene;
  scene.near_range_m = 8.0;
  scene.boxes.push_back({{4.0, -3.0, 0.0}, {4.5, -0.5, 1.0}, {150, 60, 40}});   // near barrier, right
  scene.boxes.push_back({{14.0, 0.5, 0.0}, {14.5, 6.0, 3.0}, {150, 60, 40}});   // far barrier, left
  TraversabilityLearner learner{PerceptionOptions{}, RobotDescription{}};
  TraversabilityEvidence e;
  for (int k = 0; k < 3; ++k) {
    scene.seed = 100 + k;
    e = Step(learner, testing::RenderScene(scene), StateAt(0.1 * k));
  }
  const ModelLibrary& lib = learner.library();
  int ground_models = 0, obstacle_models = 0;
  for (const Model& m : lib.models())
    if (!m.shadow) (lib.IsTraversable(m.ObstacleProbability()) ? ground_models : obstacle_models)++;
  EXPECT_GE(ground_models, 1);
  EXPECT_GE(obstacle_models, 1);

  // Beyond-stereo windows on the far barrier are OBSTACLE, and reach the world
  // at the barrier's foot as kLearnedFar.
  const auto frame = testing::RenderScene(scene);
  const WindowClassification& w = learner.last_classifications().at(0);
  int far_barrier = 0, far_barrier_obstacle = 0;
  for (const WindowResult& x : w.windows) {
    bool all_far_barrier = true;
    for (int v = x.v0; v < x.v0 + 16 && all_far_barrier; ++v)
      for (int u = x.u0; u < x.u0 + 16; ++u)
        if (frame.what[frame.range.index(u, v)] != 2) all_far_barrier = false;
    if (!all_far_barrier) continue;
    ++far_barrier;
    EXPECT_TRUE(x.beyond_stereo);
    far_barrier_obstacle += x.cls == WindowClass::kObstacle;
  }
  ASSERT_GT(far_barrier, 5);
  EXPECT_GE(far_barrier_obstacle, 0.9 * far_barrier) << far_barrier_obstacle << " of " << far_barrier;
  int far_obstacles_at_foot = 0;
  for (const CellEvidence& c : e.cells)
    if (c.source == EvidenceSource::kLearnedFar && c.obstacle_probability > 0.5f)
      far_obstacles_at_foot += std::fabs(c.position_W_m.x() - 14.0) < 0.6;
  EXPECT_GE(far_obstacles_at_foot, 3);
}

}  // namespace
}  // namespace lagr::perception
