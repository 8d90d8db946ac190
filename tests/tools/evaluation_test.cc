// Scoring against true labels (tools/eval/evaluation.h) on synthetic label, class,
// range and stereo-label images: counts, the error split, sky and NONE never
// scored, within/beyond stereo, and seeded sampling.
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
  perception::FeatureWeights w;
  ApplyFeatureSetting(FeatureSetting::kNoTexture, &w);
  EXPECT_EQ(std::vector<double>({w.rg, w.gb, w.intensity, w.lbp, w.contrast}), std::vector<double>({1, 1, 1, 0, 0}));
  w = {};
  ApplyFeatureSetting(FeatureSetting::kNoColor, &w);
  EXPECT_EQ(std::vector<double>({w.rg, w.gb, w.intensity, w.lbp, w.contrast}), std::vector<double>({0, 0, 1, 1, 1}));
  w = {};
  ApplyFeatureSetting(FeatureSetting::kOnlyColor, &w);
  EXPECT_EQ(std::vector<double>({w.rg, w.gb, w.intensity, w.lbp, w.contrast}), std::vector<double>({1, 1, 0, 0, 0}));
  EXPECT_EQ(ParseFeatureSetting("only-color"), FeatureSetting::kOnlyColor);
}

TEST(EvaluationTest, TableHasThePapersColumns) {
  const std::string md = TallyTableMarkdown("T", ScoreAll(SyntheticView()).all);
  EXPECT_THAT(md, ::testing::HasSubstr("| 1023 | 511 | 50.0 | 512 | 50.0 |"));
  EXPECT_THAT(md, ::testing::HasSubstr("| percent of errors | 50.0 | 50.0 | 0.0 |"));
}

}  // namespace
}  // namespace lagr::tools
