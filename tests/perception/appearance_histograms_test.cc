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

}  // namespace
}  // namespace lagr::perception
