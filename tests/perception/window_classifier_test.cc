#include "perception/learner/window_classifier.h"

#include <gtest/gtest.h>

#include "tests/perception/learner_test_helpers.h"

namespace lagr::perception {
namespace {

using testing::TestCameraPose_VC;
using testing::TestIntrinsics;

class WindowClassifierTest : public ::testing::Test {
 protected:
  FlatGroundCamera camera_{TestIntrinsics(), Eigen::Isometry3d::Identity(), TestCameraPose_VC()};
};

TEST_F(WindowClassifierTest, FlatGroundPointOfTheOpticalCentreLiesAtHeightOverTanPitch) {
  const auto p = camera_.GroundPoint_W(160.0, 120.0, 100.0);
  ASSERT_TRUE(p.has_value());
  EXPECT_NEAR(p->x(), 1.0 / std::tan(20.0 * M_PI / 180.0), 1e-9);
  EXPECT_NEAR(p->y(), 0.0, 1e-9);
  EXPECT_NEAR(p->z(), 0.0, 1e-9);
  // Above the horizon (pitch 20 deg: v < 120 - 250 tan 20) there is no ground.
  EXPECT_FALSE(camera_.GroundPoint_W(160.0, 20.0, 100.0).has_value());
}

TEST_F(WindowClassifierTest, BottomUpProjectionMapsATallObstacleToItsBaseOnly) {
  WindowClassification w;
  w.Reset(320, 240, 16);
  // Column 10: ground at rows 14..12, an obstacle from row 11 up to row 0
  // (well above the horizon), i.e. a tall pole.
  for (int r = 12; r < 15; ++r) w.at(10, r).cls = WindowClass::kGround;
  for (int r = 0; r <= 11; ++r) w.at(10, r).cls = WindowClass::kObstacle;
  AssignGroundPoints(camera_, 60.0, &w);
  const auto base = camera_.GroundPoint_W(10 * 16 + 8.0, 11 * 16 + 16.0, 60.0);
  ASSERT_TRUE(base.has_value());
  for (int r = 0; r <= 11; ++r) {
    const WindowResult& x = w.at(10, r);
    ASSERT_TRUE(x.has_ground) << "row " << r;
    EXPECT_NEAR((x.ground_W - base->head<2>()).norm(), 0.0, 1e-9) << "row " << r << " mapped to " << x.ground_W.transpose();
    EXPECT_EQ(x.run_base, r == 11) << "row " << r;
  }
  // Ground windows map to their own centres, nearer than the base.
  EXPECT_LT(w.at(10, 13).ground_W.x(), base->x());
  // Evidence: the three ground windows plus one point for the whole pole.
  std::vector<CellEvidence> out;
  WindowClassifier::AppendFarEvidence(w, &out);
  ASSERT_EQ(out.size(), 4u);
  EXPECT_EQ(out.back().source, EvidenceSource::kLearnedFar);
}

TEST_F(WindowClassifierTest, AGroundGapStartsANewObstacleRun) {
  WindowClassification w;
  w.Reset(320, 240, 16);
  w.at(3, 14).cls = WindowClass::kObstacle;
  w.at(3, 13).cls = WindowClass::kGround;
  w.at(3, 12).cls = WindowClass::kObstacle;
  AssignGroundPoints(camera_, 60.0, &w);
  EXPECT_TRUE(w.at(3, 14).run_base);
  EXPECT_TRUE(w.at(3, 12).run_base);
  EXPECT_GT(w.at(3, 12).ground_W.x(), w.at(3, 14).ground_W.x() + 0.1);
}

// Rows whose window centre (row 0, v = 8) is above the horizon and whose
// centre (row 14, v = 232) is below it, at the test camera's 20 deg pitch.
TEST_F(WindowClassifierTest, GroundAboveTheHorizonIsLeftUnknown) {
  WindowClassification w;
  w.Reset(320, 240, 16);
  w.at(5, 0).cls = WindowClass::kGround;
  w.at(5, 0).model_id = 3;
  w.at(5, 14).cls = WindowClass::kGround;
  AssignGroundPoints(camera_, 60.0, &w);
  EXPECT_EQ(w.at(5, 0).cls, WindowClass::kUnknown);
  EXPECT_EQ(w.at(5, 0).model_id, -1);
  EXPECT_FALSE(w.at(5, 0).has_ground);
  EXPECT_EQ(w.at(5, 14).cls, WindowClass::kGround);
  EXPECT_TRUE(w.at(5, 14).has_ground);
}

TEST_F(WindowClassifierTest, AnObstacleRunWhoseFootIsAboveTheHorizonIsLeftUnknown) {
  WindowClassification w;
  w.Reset(320, 240, 16);
  // Sky that matched an obstacle model: row 0, foot at v = 16 (horizon at v = 29).
  w.at(7, 0).cls = WindowClass::kObstacle;
  // A pole whose foot (row 1, v = 32) is just below the horizon keeps its class.
  w.at(8, 0).cls = w.at(8, 1).cls = WindowClass::kObstacle;
  AssignGroundPoints(camera_, 60.0, &w);
  EXPECT_EQ(w.at(7, 0).cls, WindowClass::kUnknown);
  EXPECT_FALSE(w.at(7, 0).run_base);
  EXPECT_EQ(w.at(8, 0).cls, WindowClass::kObstacle);
  EXPECT_TRUE(w.at(8, 1).run_base);
  std::vector<CellEvidence> out;
  WindowClassifier::AppendFarEvidence(w, &out);
  EXPECT_TRUE(out.empty()) << out.size() << " points: the sky run stands on nothing, the pole's foot lies beyond 60 m";
}

TEST_F(WindowClassifierTest, GroundBelowTheHorizonBeyondProjectionRangeStaysGround) {
  WindowClassification w;
  w.Reset(320, 240, 16);
  w.at(5, 14).cls = WindowClass::kGround;
  AssignGroundPoints(camera_, 0.5, &w);  // nearer than any ground the camera sees
  EXPECT_EQ(w.at(5, 14).cls, WindowClass::kGround);
  EXPECT_FALSE(w.at(5, 14).has_ground);
}

TEST_F(WindowClassifierTest, WindowsMatchModelsLikeCellsAndUnmatchedStayUnknown) {
  PerceptionOptions o;
  // A model learned from the synthetic ground texture.
  testing::Scene scene;
  const auto frame = testing::RenderScene(scene);
  FeatureImage features;
  features.Compute(frame.image);
  AppearanceHistograms ground;
  for (int v = 150; v < 240 - 1; ++v)
    for (int u = 1; u < 319; ++u) ground.AddLabelled(features.at(u, v), PointLabel::kGround);
  ModelLibrary lib(o);
  const int id = lib.AddCandidate(ground, true).model_id;
  WindowClassifier classifier(o);
  WindowClassification w;
  classifier.Classify(features, &frame.range, lib, camera_, &w);
  int ground_windows = 0, sky_unknown = 0, sky = 0;
  for (const WindowResult& x : w.windows) {
    const int what = frame.what[frame.range.index(x.u0 + 8, x.v0 + 8)];
    if (what == 0 && x.v0 > 130) {
      EXPECT_EQ(x.cls, WindowClass::kGround) << "window at " << x.u0 << "," << x.v0 << " dist " << x.dist;
      EXPECT_EQ(x.model_id, id);
      ground_windows += x.cls == WindowClass::kGround;
    }
    if (what == -1 && x.v0 < 16) {
      ++sky;
      sky_unknown += x.cls == WindowClass::kUnknown;
    }
  }
  EXPECT_GT(ground_windows, 100);
  EXPECT_EQ(sky_unknown, sky);
  EXPECT_EQ(w.ClassAtPixel(160, 235), WindowClass::kGround);
  EXPECT_EQ(w.ClassAtPixel(-1, 235), WindowClass::kUnknown);
}

}  // namespace
}  // namespace lagr::perception
