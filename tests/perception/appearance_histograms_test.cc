#include "perception/learner/appearance_histograms.h"

#include <gtest/gtest.h>

#include "tests/perception/learner_test_helpers.h"

namespace lagr::perception {
namespace {

using testing::SyntheticCell;

TEST(AppearanceHistogramsTest, DistIsZeroForIdenticalAppearance) {
  const auto a = Normalize(SyntheticCell(3, 600, 0, 0.2f, 0.25));
  EXPECT_DOUBLE_EQ(Dist(a, a, FeatureWeights{}), 0.0);
}

TEST(AppearanceHistogramsTest, DistSumsSquaredBinDifferencesAndTheContrastDifference) {
  // All mass in bin 2 versus all in bin 5: each histogram contributes 1 + 1.
  const auto a = Normalize(SyntheticCell(2, 100, 0, 0.1f));
  const auto b = Normalize(SyntheticCell(5, 100, 0, 0.4f));
  EXPECT_NEAR(Dist(a, b, FeatureWeights{}), 4 * 2.0 + 0.3, 1e-6);
  FeatureWeights colour_only{1, 1, 0, 0, 0};
  EXPECT_NEAR(Dist(a, b, colour_only), 2 * 2.0, 1e-6);
}

TEST(AppearanceHistogramsTest, MergeIsPointCountWeighted) {
  AppearanceHistograms a = SyntheticCell(1, 300, 0, 0.1f);
  a.Merge(SyntheticCell(6, 0, 100, 0.5f));
  const auto n = Normalize(a);
  EXPECT_EQ(a.points, 400u);
  EXPECT_EQ(a.ground, 300u);
  EXPECT_EQ(a.obstacle, 100u);
  EXPECT_NEAR(n.h[kRg][1], 0.75, 1e-6);
  EXPECT_NEAR(n.h[kLbp][6], 0.25, 1e-6);
  EXPECT_NEAR(n.contrast, (300 * 0.1 + 100 * 0.5) / 400.0, 1e-6);
  EXPECT_NEAR(a.LabelObstacleProbability(), 0.25, 1e-12);
}

// Two appearances alike in everything but their riu2 texture: all of radius
// 1 in code 8 (flat) against half in 8, half in 9; radius 2 all in 0 against
// all in 5.
struct Riu2Pair {
  NormalizedAppearance a, b;
  Riu2Pair() {
    AppearanceHistograms x = SyntheticCell(3, 100, 0, 0.2f), y = x;
    x.riu2[0][8] = 100;
    x.riu2[1][0] = 100;
    y.riu2[0][8] = 50;
    y.riu2[0][9] = 50;
    y.riu2[1][5] = 100;
    y.bins[kLbp] = {};  // the paper's LBP differs too: only the chosen texture counts
    y.bins[kLbp][7] = 100;
    a = Normalize(x);
    b = Normalize(y);
  }
};

TEST(AppearanceHistogramsTest, TheRiu2TermIsItsWeightTimesTheMeanOfTheRadiiSquaredDifferences) {
  const Riu2Pair p;
  // Radius 1: 0.5^2 + 0.5^2 = 0.5; radius 2: 1 + 1 = 2; mean 1.25.
  PerceptionOptions o;
  o.texture = TextureFeature::kLbpRiu2Multiscale;
  const double d1 = Dist(p.a, p.b, MatchWeights(o));
  EXPECT_NEAR(d1, 1.25, 1e-6) << "the paper's LBP histograms (apart by 2) must not count";
  o.weights.lbp_riu2 = 0.4;
  const double d04 = Dist(p.a, p.b, MatchWeights(o));
  EXPECT_NEAR(d04, 0.4 * 1.25, 1e-6);
  o.texture = TextureFeature::kLbp;
  const double d_lbp = Dist(p.a, p.b, MatchWeights(o));
  EXPECT_NEAR(d_lbp, 2.0, 1e-6) << "with the paper's texture only its LBP histogram counts";
  std::printf("Dist riu2 (w 1): %.6f, riu2 (w 0.4): %.6f, lbp: %.6f\n", d1, d04, d_lbp);
}

TEST(AppearanceHistogramsTest, MatchWeightsZeroTheTextureNotChosen) {
  PerceptionOptions o;
  o.weights.lbp = 0.7;
  o.weights.lbp_riu2 = 0.3;
  EXPECT_EQ(MatchWeights(o).lbp, 0.7);
  EXPECT_EQ(MatchWeights(o).lbp_riu2, 0.0);
  o.texture = TextureFeature::kLbpRiu2Multiscale;
  EXPECT_EQ(MatchWeights(o).lbp, 0.0);
  EXPECT_EQ(MatchWeights(o).lbp_riu2, 0.3);
  EXPECT_EQ(MatchWeights(o).rg, 1.0);
}

TEST(AppearanceHistogramsTest, MergeAddsTheRiu2CountsToo) {
  AppearanceHistograms a, b;
  a.riu2[0][8] = 30;
  a.points = 30;
  b.riu2[0][8] = 10;
  b.riu2[0][9] = 60;
  b.points = 70;
  a.Merge(b);
  EXPECT_EQ(a.riu2[0][8], 40u);
  EXPECT_EQ(a.riu2[0][9], 60u);
  EXPECT_NEAR(Normalize(a).riu2[0][9], 0.6, 1e-6);
}

}  // namespace
}  // namespace lagr::perception
