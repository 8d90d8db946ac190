#include "perception/obstacle_detector.h"

#include <gtest/gtest.h>

#include "tests/perception/learner_test_helpers.h"

namespace lagr::perception {
namespace {

using testing::RenderScene;
using testing::Scene;
using testing::SceneBox;

class ObstacleDetectorTest : public ::testing::Test {
 protected:
  // Counts labels over the pixels that see scene element `what` (0 ground, 1.. boxes).
  struct Tally {
    int ground = 0, obstacle = 0, none = 0;
  };
  Tally Detect(const Scene& scene, int what, RangeState state = RangeState::kNear) {
    frame_ = RenderScene(scene);
    detector_.Detect(frame_.range, &labels_);
    Tally t;
    for (std::size_t i = 0; i < labels_.label.size(); ++i) {
      if (frame_.what[i] != what || frame_.range.state[i] != state) continue;
      if (labels_.label[i] == PointLabel::kGround) ++t.ground;
      else if (labels_.label[i] == PointLabel::kObstacle) ++t.obstacle;
      else ++t.none;
    }
    return t;
  }
  PerceptionOptions options_;
  ObstacleDetector detector_{options_};
  testing::SyntheticFrame frame_;
  ObstacleLabels labels_;
};

TEST_F(ObstacleDetectorTest, AGroundPlaneIsGround) {
  const Tally t = Detect(Scene{}, 0);
  EXPECT_GT(t.ground, 10000);
  EXPECT_EQ(t.obstacle, 0);
  EXPECT_EQ(t.none, 0);
}

TEST_F(ObstacleDetectorTest, ABoxTallerThanTheMaxStepIsObstacle) {
  Scene scene;
  scene.boxes.push_back({{4.0, -1.0, 0.0}, {5.0, 1.0, 0.8}});
  const Tally box = Detect(scene, 1);
  ASSERT_GT(box.ground + box.obstacle, 1000);
  // The whole face is obstacle, its foot included (the second pass).
  EXPECT_GT(box.obstacle, 0.97 * (box.ground + box.obstacle)) << box.obstacle << " of " << box.ground + box.obstacle;
  const Tally ground = Detect(scene, 0);
  EXPECT_EQ(ground.obstacle, 0) << "ground behind or beside the box labelled obstacle";
}

TEST_F(ObstacleDetectorTest, AStepLowerThanTheMaxStepIsGround) {
  Scene scene;
  scene.step_x_m = 4.0;
  scene.step_height_m = 0.10;  // under d = 0.15
  const Tally t = Detect(scene, 0);
  EXPECT_GT(t.ground, 10000);
  EXPECT_EQ(t.obstacle, 0);
}

TEST_F(ObstacleDetectorTest, AStepHigherThanTheMaxStepIsObstacleAtItsFace) {
  Scene scene;
  scene.step_x_m = 4.0;
  scene.step_height_m = 0.40;
  const Tally t = Detect(scene, 0);
  EXPECT_GT(t.obstacle, 100);
}

TEST_F(ObstacleDetectorTest, FarPixelsAndPixelsWithoutRangeGetNoLabel) {
  Scene scene;
  scene.near_range_m = 5.0;
  const Tally far = Detect(scene, 0, RangeState::kFar);
  EXPECT_GT(far.none, 1000);
  EXPECT_EQ(far.ground + far.obstacle, 0);
  const Tally sky = Detect(scene, -1, RangeState::kNone);
  EXPECT_GT(sky.none, 1000);
  EXPECT_EQ(sky.ground + sky.obstacle, 0);
}

}  // namespace
}  // namespace lagr::perception
