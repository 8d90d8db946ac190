// Scoring against true labels (tools/eval/evaluation.h) on synthetic label, class,
// range and stereo-label images: counts, the error split, per-class recall,
// balanced accuracy and the baselines, sky and NONE never scored,
// within/beyond stereo, and seeded sampling.
#include "tools/eval/evaluation.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "sim/render/render_scene.h"
#include "tools/common/config_error.h"

namespace lagr::tools {
namespace {

using perception::PointLabel;
using perception::RangeState;
using perception::WindowClass;
using sim::TrueClass;

constexpr int kW = 64, kH = 32, kWin = 16;  // 4 x 2 windows

// A synthetic view: the top half is sky, the bottom half ground except an
// obstacle in columns 16..31 (window column 1); one NONE pixel. Windows: column
// 0 GROUND, 1 OBSTACLE, 2 OBSTACLE (wrong on ground), 3 unknown. The bottom
// window row has near range (within stereo), the top row none.
struct SyntheticView {
  sim::LabelImage truth;
  perception::WindowClassification classes;
  perception::RangeImage range;
  perception::ObstacleLabels stereo;

  SyntheticView() {
    truth.width = kW, truth.height = kH;
    truth.material_id.assign(kW * kH, 0);
    truth.true_class.assign(kW * kH, TrueClass::kGround);
    range.width = stereo.width = kW;
    range.height = stereo.height = kH;
    range.state.assign(kW * kH, RangeState::kNone);
    stereo.label.assign(kW * kH, PointLabel::kNone);
    for (int v = 0; v < kH; ++v) {
      for (int u = 0; u < kW; ++u) {
        const std::size_t i = truth.index(u, v);
        if (v < kH / 2) {
          truth.material_id[i] = sim::kSkyMaterialId;
          truth.true_class[i] = TrueClass::kNone;
        } else {
          if (u >= 16 && u < 32) truth.true_class[i] = TrueClass::kObstacle;
          range.state[i] = RangeState::kNear;
          // Stereo: right everywhere except that it calls column 40 OBSTACLE.
          stereo.label[i] = u == 40 ? PointLabel::kObstacle
                            : truth.true_class[i] == TrueClass::kObstacle ? PointLabel::kObstacle
                                                                          : PointLabel::kGround;
        }
      }
    }
    truth.true_class[truth.index(0, kH - 1)] = TrueClass::kNone;  // e.g. a pixel the truth leaves open
    classes.Reset(kW, kH, kWin);
    const WindowClass row_classes[4] = {WindowClass::kGround, WindowClass::kObstacle, WindowClass::kObstacle,
                                        WindowClass::kUnknown};
    for (int row = 0; row < classes.rows; ++row) {
      for (int col = 0; col < classes.cols; ++col) {
        classes.at(col, row).cls = row_classes[col];
        classes.at(col, row).beyond_stereo = row == 0;
      }
    }
  }
};

EvaluationScores ScoreAll(const SyntheticView& view) {
  EvaluationOptions o;
  o.all_pixels = true;
  Evaluator e(o);
  e.ScoreView(view.truth, view.classes, &view.range, &view.stereo);
  return e.scores();
}

EvaluationScores ScoreSampled(const SyntheticView& view, int points, uint64_t seed, int frames) {
  EvaluationOptions o;
  o.points_per_frame = points;
  o.seed = seed;
  Evaluator e(o);
  for (int f = 0; f < frames; ++f) e.ScoreView(view.truth, view.classes, &view.range, &view.stereo);
  return e.scores();
}

// Pixels scored: the bottom half (16 rows x 64) minus the NONE pixel.
constexpr int64_t kScorable = 16 * 64 - 1;

TEST(EvaluationTest, AllPixelsCountsEveryScorablePixelOnce) {
  const EvaluationScores s = ScoreAll(SyntheticView());
  EXPECT_EQ(s.frames, 1);
  EXPECT_EQ(s.all.points, kScorable);
  // Correct: window column 0 on ground (16 x 16 - 1 NONE) and column 1 on the obstacle.
  EXPECT_EQ(s.all.correct, (16 * 16 - 1) + 16 * 16);
  EXPECT_EQ(s.all.obstacle_for_ground, 16 * 16);  // column 2
  EXPECT_EQ(s.all.unknown, 16 * 16);              // column 3
  EXPECT_EQ(s.all.ground_for_obstacle, 0);
  EXPECT_EQ(s.all.incorrect(), 2 * 16 * 16);
  EXPECT_NEAR(s.all.percent_correct(), 100.0 * 511 / 1023, 1e-9);
}

// Truth in the synthetic view: 767 GROUND points (1023 minus the obstacle's
// 16 x 16), 256 OBSTACLE. Learner: window column 0 right on ground (255),
// column 1 right on the obstacle (256), columns 2 and 3 wrong on ground.
TEST(EvaluationTest, CountsEachTrueClassAndItsRecall) {
  const ScoreTally t = ScoreAll(SyntheticView()).all;
  EXPECT_EQ(t.ground_points, 767);
  EXPECT_EQ(t.obstacle_points, 256);
  EXPECT_EQ(t.ground_points + t.obstacle_points, t.points);
  EXPECT_EQ(t.ground_correct, 255);
  EXPECT_EQ(t.obstacle_correct, 256);
  EXPECT_EQ(t.ground_correct + t.obstacle_correct, t.correct);
  EXPECT_NEAR(t.ground_recall().value(), 100.0 * 255 / 767, 1e-9);
  EXPECT_NEAR(t.obstacle_recall().value(), 100.0, 1e-9);
  EXPECT_NEAR(t.balanced_accuracy().value(), (100.0 * 255 / 767 + 100.0) / 2, 1e-9);
  EXPECT_NEAR(t.obstacle_precision().value(), 50.0, 1e-9) << "columns 1 and 2 are called OBSTACLE";
  EXPECT_NEAR(t.always_ground_percent(), 100.0 * 767 / 1023, 1e-9);
  EXPECT_NEAR(t.majority_percent(), 100.0 * 767 / 1023, 1e-9);
  EXPECT_STREQ(t.majority_class(), "GROUND");
}

// What the figures are for: a learner that calls everything GROUND scores the
// always-GROUND baseline's percent correct, but only 50 % balanced accuracy
// and no obstacle recall.
TEST(EvaluationTest, AnAlwaysGroundLearnerIsTheBaselineAndHalfBalanced) {
  SyntheticView view;
  for (int row = 0; row < view.classes.rows; ++row) {
    for (int col = 0; col < view.classes.cols; ++col) view.classes.at(col, row).cls = WindowClass::kGround;
  }
  const ScoreTally t = ScoreAll(view).all;
  EXPECT_NEAR(t.percent_correct(), t.always_ground_percent(), 1e-9);
  EXPECT_NEAR(t.percent_correct(), 75.0, 0.1) << t.correct << " of " << t.points;
  EXPECT_NEAR(t.balanced_accuracy().value(), 50.0, 1e-9);
  EXPECT_NEAR(t.obstacle_recall().value(), 0.0, 1e-9);
  EXPECT_FALSE(t.obstacle_precision()) << "nothing was called OBSTACLE";
}

TEST(EvaluationTest, MajorityBaselineTakesTheLargerClass) {
  ScoreTally t;
  for (int k = 0; k < 3; ++k) t.Add(TrueClass::kObstacle, WindowClass::kUnknown);
  t.Add(TrueClass::kGround, WindowClass::kGround);
  EXPECT_STREQ(t.majority_class(), "OBSTACLE");
  EXPECT_NEAR(t.majority_percent(), 75.0, 1e-9);
  EXPECT_NEAR(t.always_ground_percent(), 25.0, 1e-9);
  EXPECT_NEAR(t.balanced_accuracy().value(), 50.0, 1e-9) << "ground recall 100, obstacle recall 0";
  ScoreTally sum = t;
  sum += t;
  EXPECT_EQ(sum.obstacle_points, 6);
  EXPECT_EQ(sum.ground_correct, 2);
  // One class only: its recall is defined, the other's and the balance are not.
  ScoreTally ground_only;
  ground_only.Add(TrueClass::kGround, WindowClass::kObstacle);
  EXPECT_NEAR(ground_only.ground_recall().value(), 0.0, 1e-9);
  EXPECT_FALSE(ground_only.obstacle_recall());
  EXPECT_FALSE(ground_only.balanced_accuracy());
}

TEST(EvaluationTest, JsonCarriesClassesBaselinesAndThePapersRatio) {
  const nlohmann::json j = ScoresToJson(ScoreAll(SyntheticView()));
  const nlohmann::json& a = j["all"];
  EXPECT_EQ(a["ground"]["points"], 767);
  EXPECT_EQ(a["obstacle"]["points"], 256);
  EXPECT_EQ(a["obstacle"]["correct"], 256);
  EXPECT_NEAR(a["obstacle"]["recall"].get<double>(), 100.0, 1e-9);
  EXPECT_NEAR(a["balanced_accuracy"].get<double>(), 66.62, 0.01);
  EXPECT_NEAR(a["baselines"]["always_ground"].get<double>(), 74.98, 0.01);
  EXPECT_EQ(a["baselines"]["majority_class"], "GROUND");
  EXPECT_TRUE(j["beyond_stereo"]["balanced_accuracy"].is_null()) << "no point beyond stereo";
  EXPECT_TRUE(j["beyond_stereo"]["ground"]["recall"].is_null());
  // Stereo: 1023 points, all right but column 40's 16: 98.44 %; learner 49.95 %.
  EXPECT_NEAR(j["stereo_obstacle_detection"]["percent_correct"].get<double>(), 100.0 * 1007 / 1023, 1e-9);
  EXPECT_NEAR(j["learner_to_stereo"].get<double>(), (100.0 * 511 / 1023) / (100.0 * 1007 / 1023), 1e-9);
  EXPECT_NEAR(j["within_stereo_share"].get<double>(), 100.0, 1e-9);
  EXPECT_NEAR(j["paper"]["learner_percent_correct"].get<double>(), 86.0, 0.05);
  EXPECT_NEAR(j["paper"]["stereo_percent_correct"].get<double>(), 90.9, 0.05);
  EXPECT_NEAR(j["paper"]["learner_to_stereo"].get<double>(), 0.946, 0.001);
  EXPECT_NEAR(j["paper"]["stereo_share"].get<double>(), 29.2, 0.05);
}

TEST(EvaluationTest, SummaryTableSetsThePapersFiguresBeside) {
  const EvaluationScores s = ScoreAll(SyntheticView());
  const std::string md = SummaryTableMarkdown(s);
  EXPECT_THAT(md, ::testing::HasSubstr("| learner, all | 1023 | 256 | 50.0 | 33.2 | 100.0 | 66.6 | 75.0 | 75.0 | "
                                       "86.0 of 5701 (Table 5) |"));
  EXPECT_THAT(md, ::testing::HasSubstr("| learner, beyond stereo | 0 | 0 | 0.0 | n/a | n/a | n/a |"));
  EXPECT_THAT(md, ::testing::HasSubstr("90.9 of 1663 (Table 6)"));
  EXPECT_THAT(md, ::testing::HasSubstr("Learner / stereo (percent correct over Table 6's): 0.507 here, 0.946"));
  const std::string row = Table7Row("no-color", FeatureSetting::kNoColor, s);
  EXPECT_THAT(row, ::testing::HasSubstr("| no-color | 1023 | 256 | 50.0 | 50.0 | 0.0 | 66.6 | 100.0 | n/a | n/a |"));
  EXPECT_THAT(row, ::testing::HasSubstr("| 53.3 / 76.1 |"));
  EXPECT_THAT(Table7Row("all-multiscale", FeatureSetting::kAllMultiscale, s), ::testing::EndsWith("| — |\n"))
      << "no paper figures beyond the paper's settings";
  EXPECT_THAT(SummaryLine(s), ::testing::HasSubstr("1023 points (256 obstacle), 50.0 % correct, balanced 66.6 %"));
}

TEST(EvaluationTest, SkyAndNoneAreNeverScored) {
  SyntheticView view;
  // Make every window wrong where the sky is: it must change nothing.
  for (int col = 0; col < view.classes.cols; ++col) view.classes.at(col, 0).cls = WindowClass::kObstacle;
  const EvaluationScores s = ScoreAll(view);
  EXPECT_EQ(s.all.points, kScorable);
  EXPECT_EQ(s.beyond_stereo.points, 0) << "the top window row is all sky";
  EXPECT_EQ(s.within_stereo.points, kScorable);
}

TEST(EvaluationTest, ErrorSplitIsInPercentOfTheErrors) {
  SyntheticView view;
  view.classes.at(1, 1).cls = WindowClass::kGround;  // the obstacle now called ground
  const nlohmann::json j = TallyToJson(ScoreAll(view).all);
  EXPECT_EQ(j["points"], kScorable);
  EXPECT_EQ(j["correct"], 16 * 16 - 1);
  EXPECT_EQ(j["incorrect"], 3 * 16 * 16);
  EXPECT_NEAR(j["errors"]["unknown"].get<double>(), 100.0 / 3, 1e-9);
  EXPECT_NEAR(j["errors"]["obstacle_for_ground"].get<double>(), 100.0 / 3, 1e-9);
  EXPECT_NEAR(j["errors"]["ground_for_obstacle"].get<double>(), 100.0 / 3, 1e-9);
}

TEST(EvaluationTest, BeyondStereoFollowsTheWindowFlag) {
  SyntheticView view;
  for (int col = 0; col < view.classes.cols; ++col) view.classes.at(col, 1).beyond_stereo = col >= 2;
  const EvaluationScores s = ScoreAll(view);
  EXPECT_EQ(s.within_stereo.points, 2 * 16 * 16 - 1);
  EXPECT_EQ(s.within_stereo.correct, 2 * 16 * 16 - 1);
  EXPECT_EQ(s.beyond_stereo.points, 2 * 16 * 16);
  EXPECT_EQ(s.beyond_stereo.correct, 0);
  EXPECT_EQ(s.within_stereo.points + s.beyond_stereo.points, s.all.points);
}

TEST(EvaluationTest, StereoDetectionScoresItsLabelsWithinNearRangeOnly) {
  SyntheticView view;
  // Column 50 loses its range and column 60 its label (near but unlabelled):
  // neither is scored for stereo, as in the paper's Table 6.
  for (int v = kH / 2; v < kH; ++v) {
    view.range.state[view.range.index(50, v)] = RangeState::kFar;
    view.stereo.label[view.range.index(50, v)] = PointLabel::kNone;
    view.stereo.label[view.range.index(60, v)] = PointLabel::kNone;
  }
  const ScoreTally t = ScoreAll(view).stereo_obstacle_detection;
  EXPECT_EQ(t.points, kScorable - 32);
  EXPECT_EQ(t.obstacle_for_ground, 16) << "column 40";
  EXPECT_EQ(t.unknown, 0);
  EXPECT_EQ(t.ground_for_obstacle, 0);
  EXPECT_EQ(t.correct, t.points - 16);
}

TEST(EvaluationTest, SampledScoringTakesNDistinctScorablePointsPerFrame) {
  const EvaluationScores s = ScoreSampled(SyntheticView(), 3, 7, 100);
  EXPECT_EQ(s.frames, 100);
  EXPECT_EQ(s.all.points, 300);
  EXPECT_EQ(s.beyond_stereo.points, 0) << "sky is never drawn";
  // About half the scorable pixels are correct (511 of 1023).
  EXPECT_NEAR(s.all.percent_correct(), 50.0, 10.0) << s.all.correct << " of " << s.all.points;
}

TEST(EvaluationTest, SampledScoringIsDeterministicPerSeed) {
  const SyntheticView view;
  const EvaluationScores a = ScoreSampled(view, 3, 11, 50);
  const EvaluationScores b = ScoreSampled(view, 3, 11, 50);
  const EvaluationScores c = ScoreSampled(view, 3, 12, 50);
  EXPECT_EQ(TallyToJson(a.all), TallyToJson(b.all));
  EXPECT_EQ(TallyToJson(a.stereo_obstacle_detection), TallyToJson(b.stereo_obstacle_detection));
  EXPECT_NE(TallyToJson(a.all), TallyToJson(c.all)) << "another seed should draw other points";
}

TEST(EvaluationTest, AFrameWithFewerScorablePixelsThanNScoresThemAll) {
  const EvaluationScores s = ScoreSampled(SyntheticView(), 5000, 1, 1);
  EXPECT_EQ(s.all.points, kScorable);
}

TEST(EvaluationTest, BadInputThrows) {
  EvaluationOptions o;
  o.points_per_frame = 0;
  EXPECT_THROW(o.Validate(), ConfigError);
  SyntheticView view;
  view.classes.Reset(kW * 2, kH, kWin);
  Evaluator e{EvaluationOptions{}};
  EXPECT_THROW(e.ScoreView(view.truth, view.classes, &view.range, &view.stereo), std::invalid_argument);
  EXPECT_THROW(ParseFeatureSetting("texture"), ConfigError);
}

TEST(EvaluationTest, FeatureSettingsZeroThePapersWeights) {
  // rg, gb, intensity, lbp, lbp_riu2, contrast.
  const auto weights_after = [](FeatureSetting f) {
    perception::PerceptionOptions p;
    ApplyFeatureSetting(f, &p);
    const perception::FeatureWeights& w = p.weights;
    return std::vector<double>({w.rg, w.gb, w.intensity, w.lbp, w.lbp_riu2, w.contrast});
  };
  EXPECT_EQ(weights_after(FeatureSetting::kNoTexture), std::vector<double>({1, 1, 1, 0, 0, 0}));
  EXPECT_EQ(weights_after(FeatureSetting::kNoColor), std::vector<double>({0, 0, 1, 1, 1, 1}));
  EXPECT_EQ(weights_after(FeatureSetting::kOnlyColor), std::vector<double>({1, 1, 0, 0, 0, 0}));
  EXPECT_EQ(weights_after(FeatureSetting::kAllMultiscale), std::vector<double>({1, 1, 1, 1, 1, 1}));
  EXPECT_EQ(weights_after(FeatureSetting::kNoColorMultiscale), std::vector<double>({0, 0, 1, 1, 1, 1}));
  EXPECT_EQ(ParseFeatureSetting("only-color"), FeatureSetting::kOnlyColor);
}

TEST(EvaluationTest, MultiscaleSettingsChooseTheRiu2TextureAndThePapersKeepTheVehicleFiles) {
  for (FeatureSetting f : kFeatureSettings) {
    perception::PerceptionOptions p;
    ApplyFeatureSetting(f, &p);
    const bool multiscale = f == FeatureSetting::kAllMultiscale || f == FeatureSetting::kNoColorMultiscale;
    EXPECT_EQ(p.texture, multiscale ? perception::TextureFeature::kLbpRiu2Multiscale : perception::TextureFeature::kLbp)
        << ToString(f);
    EXPECT_EQ(ParseFeatureSetting(ToString(f)), f);
    EXPECT_EQ(PaperTable7Of(f).has_value(), !multiscale) << ToString(f) << ": the paper has figures for its own four";
  }
  EXPECT_EQ(FeatureSettingNames(), std::vector<std::string>({"all", "no-texture", "no-color", "only-color",
                                                             "all-multiscale", "no-color-multiscale"}));
}

TEST(EvaluationTest, TableHasThePapersColumns) {
  const std::string md = TallyTableMarkdown("T", ScoreAll(SyntheticView()).all);
  EXPECT_THAT(md, ::testing::HasSubstr("| 1023 | 511 | 50.0 | 512 | 50.0 |"));
  EXPECT_THAT(md, ::testing::HasSubstr("| percent of errors | 50.0 | 50.0 | 0.0 |"));
  EXPECT_THAT(md, ::testing::HasSubstr("| GROUND | 767 | 255 | 33.2 | 256 | 256 |"));
  EXPECT_THAT(md, ::testing::HasSubstr("| OBSTACLE | 256 | 256 | 100.0 | 0 | 0 |"));
  EXPECT_THAT(md, ::testing::HasSubstr("Balanced accuracy 66.6 %; obstacle precision 50.0 %; baselines: always "
                                       "GROUND 75.0 %, always the majority class (GROUND) 75.0 %"));
}

}  // namespace
}  // namespace lagr::tools
