// The learner settings a fixed-drive evaluation scores (tools/eval/fixed_drive.h):
// the grid of feature settings and thresholds, their labels, what each changes
// in the learner's options, and bad thresholds.
#include "tools/eval/fixed_drive.h"

#include <gtest/gtest.h>

#include "tools/common/config_error.h"

namespace lagr::tools {
namespace {

TEST(FixedDriveTest, GridIsEverySettingTimesEveryThreshold) {
  const std::vector<LearnerVariant> none = VariantGrid({FeatureSetting::kAll, FeatureSetting::kNoColor}, {});
  ASSERT_EQ(none.size(), 2u);
  EXPECT_EQ(none[0].Label(), "all");
  EXPECT_EQ(none[1].Label(), "no-color");
  EXPECT_FALSE(none[1].accept_threshold);
  const std::vector<LearnerVariant> grid =
      VariantGrid({FeatureSetting::kAll, FeatureSetting::kOnlyColor}, {0.25, 0.45});
  ASSERT_EQ(grid.size(), 4u);
  EXPECT_EQ(grid[1].Label(), "all, accept 0.45");
  EXPECT_EQ(grid[2].Label(), "only-color, accept 0.25");
}

TEST(FixedDriveTest, AVariantChangesOnlyItsWeightsAndThreshold) {
  perception::PerceptionOptions base;
  perception::PerceptionOptions p = base;
  LearnerVariant{FeatureSetting::kNoTexture, 0.5}.Apply(&p);
  EXPECT_EQ(p.weights.lbp, 0.0);
  EXPECT_EQ(p.weights.contrast, 0.0);
  EXPECT_EQ(p.weights.rg, base.weights.rg);
  EXPECT_EQ(p.accept_threshold, 0.5);
  p = base;
  LearnerVariant{FeatureSetting::kAll, std::nullopt}.Apply(&p);
  EXPECT_EQ(p.accept_threshold, base.accept_threshold) << "no threshold: the vehicle file's";
  EXPECT_EQ(p.weights.intensity, base.weights.intensity);
  EXPECT_EQ(p.texture, base.texture);
  p = base;
  LearnerVariant{FeatureSetting::kNoColorMultiscale, std::nullopt}.Apply(&p);
  EXPECT_EQ(p.texture, perception::TextureFeature::kLbpRiu2Multiscale);
  EXPECT_EQ(p.weights.rg, 0.0);
  EXPECT_EQ(p.weights.lbp_riu2, base.weights.lbp_riu2);
}

TEST(FixedDriveTest, BadThresholdsAndNoVariantAreConfigErrors) {
  FixedDriveOptions o;
  EXPECT_THROW(o.Validate(), ConfigError) << "no variant";
  o.variants = VariantGrid({FeatureSetting::kAll}, {0.0});
  EXPECT_THROW(o.Validate(), ConfigError);
  o.variants = VariantGrid({FeatureSetting::kAll}, {-1.0});
  EXPECT_THROW(o.Validate(), ConfigError);
  o.variants = VariantGrid({FeatureSetting::kAll}, {0.3});
  EXPECT_NO_THROW(o.Validate());
  o.scoring.points_per_frame = 0;
  EXPECT_THROW(o.Validate(), ConfigError);
}

}  // namespace
}  // namespace lagr::tools
