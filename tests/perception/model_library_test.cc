#include "perception/learner/model_library.h"

#include <optional>
#include <string>

#include <gtest/gtest.h>

#include "tests/perception/learner_test_helpers.h"

namespace lagr::perception {
namespace {

using testing::SyntheticCell;
using Outcome = ModelLibrary::Outcome;

class ModelLibraryTest : public ::testing::Test {
 protected:
  static PerceptionOptions Options(int limit = 40) {
    PerceptionOptions o;
    o.model_limit = limit;
    return o;
  }
  // Ground cells look like bin b; obstacle cells like bin b too (appearance
  // and traversability are independent here).
  static AppearanceHistograms Ground(int bin, uint32_t n = 600, double spread = 0.0) {
    return SyntheticCell(bin, n, 0, 0.1f, spread);
  }
  static AppearanceHistograms Obstacle(int bin, uint32_t n = 600, double spread = 0.0) {
    return SyntheticCell(bin, 0, n, 0.1f, spread);
  }
};

TEST_F(ModelLibraryTest, FirstCandidateIsCopiedIntoTheFirstModel) {
  ModelLibrary lib(Options());
  const AppearanceHistograms cell = SyntheticCell(2, 500, 20, 0.3f, 0.1);
  const auto r = lib.AddCandidate(cell, true);
  EXPECT_EQ(r.outcome, Outcome::kFirstModel);
  ASSERT_EQ(lib.models().size(), 1u);
  const Model& m = lib.models()[0];
  EXPECT_EQ(m.appearance.bins, cell.bins);
  EXPECT_EQ(m.appearance.points, 520u);
  EXPECT_EQ(m.appearance.obstacle, 20u);
  EXPECT_DOUBLE_EQ(m.appearance.contrast_sum, cell.contrast_sum);
  EXPECT_NEAR(m.ObstacleProbability(), 20.0 / 520.0, 1e-12);
}

TEST_F(ModelLibraryTest, SimilarSameTypeCellMergesWeightedByPointCount) {
  ModelLibrary lib(Options());
  lib.AddCandidate(Ground(3, 600), true);
  const auto r = lib.AddCandidate(Ground(3, 600, 0.1), true);  // Dist = 4 * 2 * 0.01 = 0.08 < 0.1
  EXPECT_EQ(r.outcome, Outcome::kMerged) << "dist " << r.dist;
  ASSERT_EQ(lib.models().size(), 1u);
  EXPECT_EQ(lib.models()[0].appearance.points, 1200u);
  EXPECT_NEAR(lib.models()[0].normalized.h[kRg][4], 60.0 / 1200.0, 1e-6);
}

TEST_F(ModelLibraryTest, DissimilarCellFoundsANewModel) {
  ModelLibrary lib(Options());
  lib.AddCandidate(Ground(1), true);
  const auto r = lib.AddCandidate(Ground(6), true);
  EXPECT_EQ(r.outcome, Outcome::kNewModel);
  EXPECT_EQ(lib.prime_count(), 2);
}

TEST_F(ModelLibraryTest, CellsOnlyMergeWithModelsOfTheSameTraversabilityType) {
  ModelLibrary lib(Options());
  const int ground_model = lib.AddCandidate(Ground(3), true).model_id;
  const auto r = lib.AddCandidate(Obstacle(3), false);  // same look, opposite type
  EXPECT_NE(r.outcome, Outcome::kMerged);
  EXPECT_NE(r.model_id, ground_model);
  const Model* g = lib.Find(ground_model);
  ASSERT_NE(g, nullptr);
  EXPECT_EQ(g->appearance.obstacle, 0u) << "the ground model absorbed obstacle points";
}

TEST_F(ModelLibraryTest, PastTheModelLimitTheTwoMostSimilarMerge) {
  ModelLibrary lib(Options(/*limit=*/3));
  lib.AddCandidate(Ground(0), true);
  lib.AddCandidate(Ground(3), true);
  lib.AddCandidate(Ground(7), true);
  ASSERT_EQ(lib.prime_count(), 3);
  // Close to bin 7's model but above the merge threshold: Dist = 4 * 2 * 0.3^2.
  const auto r = lib.AddCandidate(Ground(6, 600, 0.7), true);
  EXPECT_EQ(r.outcome, Outcome::kNewModel);
  EXPECT_EQ(lib.prime_count(), 3);
  // The new model (id 3) merged into the model of bin 7 (id 2, the older survives).
  EXPECT_EQ(r.model_id, 2);
  EXPECT_EQ(lib.Resolve(3), 2);
  EXPECT_EQ(lib.Find(2)->appearance.points, 1200u);
}

TEST_F(ModelLibraryTest, AModelFreezesAtTenThousandPoints) {
  ModelLibrary lib(Options());
  const int id = lib.AddCandidate(Ground(3, 9800), true).model_id;
  auto r = lib.AddCandidate(Ground(3, 600), true);
  EXPECT_EQ(r.outcome, Outcome::kMerged);
  EXPECT_EQ(lib.Find(id)->appearance.points, 10400u);
  r = lib.AddCandidate(Ground(3, 600), true);
  EXPECT_EQ(r.outcome, Outcome::kLinkedFrozen);
  EXPECT_EQ(r.model_id, id);
  EXPECT_EQ(lib.Find(id)->appearance.points, 10400u) << "a frozen model absorbed points";
  EXPECT_EQ(lib.Find(id)->associated_points, 11000u);
}

TEST_F(ModelLibraryTest, PeriodicSweepMergesModelsThatBecameSimilarAndOnlyOfTheSameType) {
  ModelLibrary lib(Options());
  // Two ground models Dist 4 * 2 * 0.15^2 = 0.18 apart: distinct when made.
  const int a = lib.AddCandidate(SyntheticCell(3, 600, 0, 0.1f, 0.0), true).model_id;
  const int b = lib.AddCandidate(SyntheticCell(3, 600, 0, 0.1f, 0.15), true).model_id;
  ASSERT_NE(a, b);
  EXPECT_EQ(lib.Sweep(), 0);
  // A large cell closer to b (0.02) than to a (0.08) pulls b towards a.
  EXPECT_EQ(lib.AddCandidate(SyntheticCell(3, 6000, 0, 0.1f, 0.10), true).model_id, b);
  const double d = Dist(lib.Find(a)->normalized, lib.Find(b)->normalized, FeatureWeights{});
  ASSERT_LT(d, PerceptionOptions{}.merge_threshold);
  // Bumper evidence makes b an obstacle model: similar, but not the same type.
  lib.AddExperience(b, 0.0, 1e6);
  EXPECT_EQ(lib.Sweep(), 0) << "a ground and an obstacle model merged (Dist " << d << ")";
  // Driving over it makes it traversable again: now the sweep merges them.
  lib.AddExperience(b, 1e7, 0.0);
  EXPECT_EQ(lib.Sweep(), 1);
  EXPECT_EQ(lib.prime_count(), 1);
  EXPECT_EQ(lib.Resolve(b), a) << "the older model survives";
  EXPECT_EQ(lib.Find(a)->appearance.points, 7200u);
  EXPECT_DOUBLE_EQ(lib.Find(a)->experience_ground, 1e7);
}

TEST_F(ModelLibraryTest, ShadowTakesNoPartInMatchingUntilItOutgrowsItsPrime) {
  ModelLibrary lib(Options());
  const int prime = lib.AddCandidate(Ground(3, 1500), true).model_id;
  auto r = lib.AddCandidate(Obstacle(3, 600), false);
  EXPECT_EQ(r.outcome, Outcome::kNewShadow);
  const int shadow = r.model_id;
  EXPECT_TRUE(lib.Find(shadow)->shadow);
  EXPECT_EQ(lib.Find(prime)->shadow_id, shadow);
  // Classification still sees only the prime.
  const auto best = lib.FindBestMatch(Normalize(Ground(3)), 0.2);
  ASSERT_TRUE(best.has_value());
  EXPECT_EQ(best->model_id, prime);
  r = lib.AddCandidate(Obstacle(3, 600), false);
  EXPECT_EQ(r.outcome, Outcome::kMergedShadow);
  EXPECT_EQ(lib.Resolve(prime), prime);
  r = lib.AddCandidate(Obstacle(3, 600), false);  // 1800 > 1500: promotion
  EXPECT_EQ(r.outcome, Outcome::kPromotedShadow);
  EXPECT_EQ(lib.Resolve(prime), shadow) << "cells linked to the prime must now see the shadow";
  EXPECT_FALSE(lib.Find(shadow)->shadow);
  EXPECT_FALSE(lib.IsTraversable(lib.ObstacleProbability(prime)));
  EXPECT_EQ(lib.prime_count(), 1);
  EXPECT_EQ(lib.FindBestMatch(Normalize(Ground(3)), 0.2)->model_id, shadow);
}

TEST_F(ModelLibraryTest, MatchingUsesTheRiu2WeightWithThatTexture) {
  // A model whose radius-1 riu2 histogram is all code 8; windows alike in
  // everything else with all of it in code 9: f = (1 + 1 + 0) / 2 = 1 per unit
  // weight.
  AppearanceHistograms model = Ground(3), window = Ground(3);
  model.riu2[0][8] = model.riu2[1][8] = model.points;
  window.riu2[0][9] = window.points;
  window.riu2[1][8] = window.points;
  const auto best_dist = [&](TextureFeature texture, double weight) -> std::optional<double> {
    PerceptionOptions o = Options();
    o.texture = texture;
    o.weights.lbp_riu2 = weight;
    ModelLibrary lib(o);
    lib.AddCandidate(model, true);
    const auto m = lib.FindBestMatch(Normalize(window), 0.35);
    return m ? std::optional<double>(m->dist) : std::nullopt;
  };
  const auto w1 = best_dist(TextureFeature::kLbpRiu2Multiscale, 1.0);
  const auto w02 = best_dist(TextureFeature::kLbpRiu2Multiscale, 0.2);
  const auto lbp = best_dist(TextureFeature::kLbp, 1.0);
  std::printf("best match Dist: riu2 weight 1 %s, weight 0.2 %s, texture lbp %s\n",
              w1 ? std::to_string(*w1).c_str() : "none (over 0.35)", w02 ? std::to_string(*w02).c_str() : "none",
              lbp ? std::to_string(*lbp).c_str() : "none");
  EXPECT_FALSE(w1.has_value()) << "Dist 1 is over the 0.35 threshold";
  ASSERT_TRUE(w02.has_value());
  EXPECT_NEAR(*w02, 0.2, 1e-6);
  ASSERT_TRUE(lbp.has_value());
  EXPECT_NEAR(*lbp, 0.0, 1e-12) << "the paper's texture ignores the riu2 histograms";
}

TEST_F(ModelLibraryTest, ExperienceMovesAModelsTraversability) {
  ModelLibrary lib(Options());
  const int id = lib.AddCandidate(Obstacle(2, 600), false).model_id;
  EXPECT_DOUBLE_EQ(lib.ObstacleProbability(id), 1.0);
  lib.AddExperience(id, 1800.0, 0.0);
  EXPECT_DOUBLE_EQ(lib.ObstacleProbability(id), 0.25);
  lib.AddExperience(-1, 1e6, 0.0);  // no model: nothing happens
  EXPECT_DOUBLE_EQ(lib.ObstacleProbability(id), 0.25);
}

}  // namespace
}  // namespace lagr::perception
