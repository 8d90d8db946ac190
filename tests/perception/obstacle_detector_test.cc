#include "perception/obstacles/obstacle_detector.h"

#include <algorithm>
#include <array>
#include <cmath>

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
  ObstacleDetector detector_{options_, RobotDescription{}};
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

// A hand-made range image: each column sees flat ground out to x = 2 m, then a
// surface rising from its foot at x = 2 m to `height_m`, with `run_m` of run
// (0: a vertical face), seen row by row bottom-up (near to far), as a column
// scan visits it. Row v's point is on the ground for the bottom rows, then on
// the rising surface.
RangeImage RisingSurface(double height_m, double run_m, int ground_rows = 60, int surface_rows = 100,
                         int columns = 8) {
  RangeImage r;
  r.width = columns;
  r.height = ground_rows + surface_rows;
  const std::size_t n = static_cast<std::size_t>(r.width) * r.height;
  r.points_V.resize(n);
  r.points_W.resize(n);
  r.state.assign(n, RangeState::kNear);
  r.range_m.assign(n, 1.0f);
  for (int v = 0; v < r.height; ++v) {
    const int k = r.height - 1 - v;  // 0 at the bottom row
    for (int u = 0; u < r.width; ++u) {
      Eigen::Vector3f p;
      if (k < ground_rows) {
        p = {0.5f + 1.5f * k / ground_rows, 0.02f * u, 0.0f};
      } else {
        const double t = double(k - ground_rows + 1) / surface_rows;  // 0..1 up the surface
        p = {static_cast<float>(2.0 + run_m * t), 0.02f * u, static_cast<float>(height_m * t)};
      }
      r.points_V[r.index(u, v)] = r.points_W[r.index(u, v)] = p;
    }
  }
  return r;
}

TEST_F(ObstacleDetectorTest, AVerticalFaceIsObstacleFromItsFootAndAGentleSlopeOfTheSameHeightIsGround) {
  // §3.1: the patch that rises high enough and abruptly enough is the
  // obstacle, its lowest d metres included (they are not drivable ground: the
  // second pass). A slope under max_ground_slope (0.5) rising as high is
  // ground all the way up: the reference follows it.
  const int ground_rows = 60, surface_rows = 100, columns = 8;
  auto count = [&](const RangeImage& r, bool surface, PointLabel l) {
    int c = 0;
    for (int v = 0; v < r.height; ++v)
      for (int u = 0; u < r.width; ++u)
        c += (r.height - 1 - v >= ground_rows) == surface && labels_.at(u, v) == l;
    return c;
  };
  const RangeImage face = RisingSurface(1.0, 0.0, ground_rows, surface_rows, columns);
  detector_.Detect(face, &labels_);
  // All but its lowest row (1 cm up, 2.5 cm beyond the last ground point:
  // reachable along a drivable slope, so honestly ground).
  EXPECT_GE(count(face, true, PointLabel::kObstacle), (surface_rows - 1) * columns)
      << count(face, true, PointLabel::kGround) << " face pixels GROUND (the face's foot is under d = 0.15 m)";
  EXPECT_EQ(count(face, false, PointLabel::kGround), ground_rows * columns) << "ground in front of the face";

  const RangeImage slope = RisingSurface(1.0, 1.0 / 0.4, ground_rows, surface_rows, columns);  // rise/run 0.4
  detector_.Detect(slope, &labels_);
  EXPECT_EQ(count(slope, true, PointLabel::kGround), surface_rows * columns)
      << count(slope, true, PointLabel::kObstacle) << " slope pixels OBSTACLE";
  EXPECT_EQ(count(slope, false, PointLabel::kGround), ground_rows * columns);

  // A face exactly d high is not an obstacle (it must rise more than d), nor is its foot.
  const RangeImage low = RisingSurface(0.15, 0.0, ground_rows, surface_rows, columns);
  detector_.Detect(low, &labels_);
  EXPECT_EQ(count(low, true, PointLabel::kObstacle), 0);
}

// Hand-made columns, all alike, of points (x, z) in V, bottom-up (near to far).
RangeImage Columns(const std::vector<Eigen::Vector2f>& profile, int columns = 40) {
  RangeImage r;
  r.width = columns;
  r.height = static_cast<int>(profile.size());
  const std::size_t n = static_cast<std::size_t>(r.width) * r.height;
  r.points_V.resize(n);
  r.points_W.resize(n);
  r.state.assign(n, RangeState::kNear);
  r.range_m.assign(n, 3.0f);
  for (int k = 0; k < r.height; ++k)
    for (int u = 0; u < r.width; ++u) {
      const std::size_t i = r.index(u, r.height - 1 - k);
      r.points_V[i] = r.points_W[i] = Eigen::Vector3f(profile[k].x(), 0.05f * u, profile[k].y());
    }
  return r;
}

// Relief obstacles (ObstacleLabels::relief) are the ground's shape: what lies
// more than d below the ground reference (a ditch's bed seen from its lip) and
// what the steep-face marker turns; what rises above the ground (grass, a box,
// a wall) is not, and ground is never relief.
TEST(ObstacleDetectorReliefTest, PointsBelowTheGroundAndSteepFacesAreReliefRisingObstaclesAreNot) {
  ObstacleDetector detector{PerceptionOptions{}, RobotDescription{}};
  ObstacleLabels labels;
  const auto tally = [&](const RangeImage& r, float lo_x, float hi_x) {
    std::array<int, 3> t{0, 0, 0};  // ground, obstacle, relief obstacle
    for (std::size_t i = 0; i < labels.label.size(); ++i) {
      const float x = r.points_V[i].x();
      if (x < lo_x || x >= hi_x) continue;
      if (labels.label[i] == PointLabel::kGround) {
        EXPECT_EQ(labels.relief[i], 0) << "ground is never relief";
      }
      t[0] += labels.label[i] == PointLabel::kGround;
      t[1] += labels.label[i] == PointLabel::kObstacle;
      t[2] += labels.label[i] == PointLabel::kObstacle && labels.relief[i] != 0;
    }
    return t;
  };
  std::vector<Eigen::Vector2f> ditch, wall, face;
  for (float x = 0.8f; x < 3.0f; x += 0.02f) ditch.emplace_back(x, 0.0f), wall.emplace_back(x, 0.0f);
  for (float x = 3.2f; x < 4.0f; x += 0.02f) ditch.emplace_back(x, -1.0f), wall.emplace_back(x, 1.0f);
  const RangeImage d = Columns(ditch);
  detector.Detect(d, &labels);
  auto t = tally(d, 3.1f, 9.0f);
  EXPECT_GT(t[1], 0);
  EXPECT_EQ(t[2], t[1]) << "the bed, 1 m below the lip";
  const RangeImage w = Columns(wall);
  detector.Detect(w, &labels);
  t = tally(w, 3.1f, 9.0f);
  EXPECT_GT(t[1], 0);
  EXPECT_EQ(t[2], 0) << "a wall rising 1 m";
  // A 26-degree face, gentle enough for the column scan (0.49 rise over run)
  // but too steep to climb: only the marker finds it, and its points are relief.
  for (float x = 0.8f; x < 5.0f; x += 0.02f) face.emplace_back(x, std::max(0.0f, x - 2.0f) * std::tan(0.4538f));
  RangeImage f = Columns(face, 61);
  detector.Detect(f, &labels);
  t = tally(f, 2.6f, 9.0f);
  EXPECT_GT(t[1], 0);
  EXPECT_EQ(t[2], t[1]) << t[1] << " OBSTACLE pixels on the face";
}

}  // namespace
}  // namespace lagr::perception
