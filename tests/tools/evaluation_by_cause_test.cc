// Obstacle recall by cause (tools/eval/evaluation.h) on a small world built
// here and rendered by the real renderer: a grass face of 35 degrees on the
// left of the view, a ditch with 40-degree banks on the right, a crate ahead.
// The label image carries each pixel's cause (sim/render/renderer.h); the
// evaluator tallies the truly OBSTACLE points within stereo range by it, for
// a learner and for stereo detection, here synthetic ones that call OBSTACLE
// only in the left half of the image.
#include <cmath>
#include <cstdio>
#include <numbers>

#include <gtest/gtest.h>

#include "planner/world_model/world_model.h"
#include "sim/render/renderer.h"
#include "sim/truth/ground_truth.h"
#include "sim/world/heightfield.h"
#include "sim/world/world_loader.h"
#include "tools/eval/evaluation.h"

namespace lagr::tools {
namespace {

using perception::PointLabel;
using perception::RangeState;
using perception::WindowClass;
using sim::TrueCause;
using sim::TrueClass;

constexpr int kW = 320, kH = 240, kWin = 16;

// North of the line (left, looking east) a face rising east from x = 6 and a
// plateau; south of it (right) a ditch 1 m deep across x = 6 to 9.4.
constexpr const char* kWorld = R"(
terrain:
  min: [-10, -14]
  max: [30, 14]
  base_material: field_grass
  ramps:
    - {start: [6, 5], heading_deg: 0, length_m: 3, width_m: 8, slope_deg: 35}
    - {start: [6, -5], heading_deg: 0, length_m: 1.192, width_m: 8, slope_deg: -40}
    - {start: [8.192, -5], heading_deg: 0, length_m: 1.192, width_m: 8, slope_deg: 40}
obstacles:
  - {kind: box, name: crate, position: [7, 0], size: [0.6, 0.6, 0.6]}
course: {start: [-5, 0], goal: [25, 0], seed: 2}
)";

// A camera 1.4 m up at the origin looking east, 14 degrees down.
Eigen::Isometry3d CameraLookingEast() {
  const double pitch = 14.0 * std::numbers::pi / 180.0;
  const Eigen::Vector3d z(std::cos(pitch), 0.0, -std::sin(pitch));
  const Eigen::Vector3d x(0.0, -1.0, 0.0);
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  X_WC.linear().col(0) = x;
  X_WC.linear().col(1) = z.cross(x);
  X_WC.linear().col(2) = z;
  X_WC.translation() = Eigen::Vector3d(0.0, 0.0, 1.4);
  return X_WC;
}

PinholeIntrinsics Intrinsics() {
  PinholeIntrinsics K;
  K.width = kW, K.height = kH;
  K.fx_px = K.fy_px = 0.5 * kW / std::tan(0.5 * 70.0 * std::numbers::pi / 180.0);
  K.cx_px = 0.5 * (kW - 1), K.cy_px = 0.5 * (kH - 1);
  return K;
}

class EvaluationByCauseTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const sim::World world = sim::LoadWorldFromString(kWorld, "faces_and_drops.yaml");
    const sim::Heightfield hf = sim::Heightfield::Build(world);
    sim::Renderer renderer(world, hf);
    view_ = new sim::RenderedView(renderer.Render(CameraLookingEast(), Intrinsics()));
  }
  static void TearDownTestSuite() { delete view_; }

  // Every pixel within stereo range; the learner and stereo call the left half
  // OBSTACLE and the right half GROUND.
  static EvaluationScores Score(const RobotMapsAtView* maps = nullptr) {
    perception::WindowClassification classes;
    classes.Reset(kW, kH, kWin);
    for (int row = 0; row < classes.rows; ++row) {
      for (int col = 0; col < classes.cols; ++col) {
        classes.at(col, row).cls = col < classes.cols / 2 ? WindowClass::kObstacle : WindowClass::kGround;
        classes.at(col, row).beyond_stereo = false;
      }
    }
    perception::RangeImage range;
    perception::ObstacleLabels stereo;
    range.width = stereo.width = kW;
    range.height = stereo.height = kH;
    range.state.assign(kW * kH, RangeState::kNear);
    range.X_WV = Eigen::Isometry3d::Identity();  // the vehicle at the origin: the camera's pose is X_VC
    range.X_VC = CameraLookingEast();
    stereo.label.assign(kW * kH, PointLabel::kGround);
    for (int v = 0; v < kH; ++v) {
      for (int u = 0; u < kW / 2; ++u) stereo.label[static_cast<std::size_t>(v) * kW + u] = PointLabel::kObstacle;
    }
    EvaluationOptions o;
    o.all_pixels = true;
    Evaluator e(o);
    e.ScoreView(view_->labels, classes, &range, &stereo, maps);
    return e.scores();
  }

  // Truly OBSTACLE pixels of a cause in the columns [u0, u1).
  static int64_t Pixels(TrueCause cause, int u0, int u1) {
    int64_t n = 0;
    for (int v = 0; v < kH; ++v) {
      for (int u = u0; u < u1; ++u) {
        const std::size_t i = view_->labels.index(u, v);
        n += view_->labels.true_class[i] == TrueClass::kObstacle && view_->labels.true_cause[i] == cause;
      }
    }
    return n;
  }

  static sim::RenderedView* view_;
};
sim::RenderedView* EvaluationByCauseTest::view_ = nullptr;

TEST_F(EvaluationByCauseTest, LabelImageCarriesTheTrueMapsCauseOnTheGround) {
  const sim::LabelImage& labels = view_->labels;
  ASSERT_EQ(labels.true_cause.size(), labels.true_class.size());
  const int64_t face_left = Pixels(TrueCause::kSlope, 0, kW / 2), face_right = Pixels(TrueCause::kSlope, kW / 2, kW);
  const int64_t drop_left = Pixels(TrueCause::kDrop, 0, kW / 2), drop_right = Pixels(TrueCause::kDrop, kW / 2, kW);
  const int64_t solid = Pixels(TrueCause::kSolid, 0, kW);
  std::printf("[ figures  ] face px %lld left / %lld right, drop px %lld left / %lld right, solid px %lld\n",
              static_cast<long long>(face_left), static_cast<long long>(face_right),
              static_cast<long long>(drop_left), static_cast<long long>(drop_right), static_cast<long long>(solid));
  EXPECT_GT(face_left, 2000) << "the face fills part of the left half";
  EXPECT_EQ(face_right, 0);
  EXPECT_GT(drop_right, 300) << "the ditch's far bank, in the right half";
  EXPECT_EQ(drop_left, 0);
  EXPECT_GT(solid, 300) << "the crate";
  // A GROUND pixel has cause kGround; an OBSTACLE pixel never does.
  for (std::size_t i = 0; i < labels.true_class.size(); ++i) {
    if (labels.true_class[i] == TrueClass::kGround) {
      ASSERT_EQ(labels.true_cause[i], TrueCause::kGround) << i;
    } else if (labels.true_class[i] == TrueClass::kObstacle) {
      ASSERT_NE(labels.true_cause[i], TrueCause::kGround) << i;
    }
  }
}

TEST_F(EvaluationByCauseTest, TalliesObstacleRecallWithinStereoByCause) {
  const EvaluationScores s = Score();
  const auto& learner = s.within_stereo_by_cause;
  const auto& stereo = s.stereo_detection_by_cause;
  const ScoreTally& face = learner[static_cast<int>(TrueCause::kSlope)];
  const ScoreTally& drop = learner[static_cast<int>(TrueCause::kDrop)];
  std::printf("[ figures  ] learner: faces %lld points, recall %.1f %%; drops %lld points, recall %.1f %%\n",
              static_cast<long long>(face.obstacle_points), face.obstacle_recall().value_or(-1),
              static_cast<long long>(drop.obstacle_points), drop.obstacle_recall().value_or(-1));
  EXPECT_EQ(face.obstacle_points, Pixels(TrueCause::kSlope, 0, kW));
  EXPECT_EQ(drop.obstacle_points, Pixels(TrueCause::kDrop, 0, kW));
  EXPECT_EQ(face.ground_points, 0) << "only OBSTACLE points are tallied by cause";
  EXPECT_NEAR(face.obstacle_recall().value(), 100.0, 1e-9) << "faces on the left, called OBSTACLE";
  EXPECT_NEAR(drop.obstacle_recall().value(), 0.0, 1e-9) << "drops on the right, called GROUND";
  EXPECT_EQ(drop.ground_for_obstacle, drop.obstacle_points);
  EXPECT_FALSE(learner[static_cast<int>(TrueCause::kMaterial)].obstacle_recall().has_value()) << "none here";
  // Stereo says the same, on the same points (all near range).
  EXPECT_EQ(stereo[static_cast<int>(TrueCause::kSlope)].obstacle_points, face.obstacle_points);
  EXPECT_NEAR(stereo[static_cast<int>(TrueCause::kSlope)].obstacle_recall().value(), 100.0, 1e-9);
  EXPECT_NEAR(stereo[static_cast<int>(TrueCause::kDrop)].obstacle_recall().value(), 0.0, 1e-9);
  // The causes add up to the obstacle points within stereo.
  int64_t sum = 0;
  for (const ScoreTally& t : learner) sum += t.obstacle_points;
  EXPECT_EQ(sum, s.within_stereo.obstacle_points);
}

// What the robot holds at the points: a world model that says OBSTACLE north
// of the line (the face) and GROUND south of it (the ditch), and a learner
// that has seen nothing. Each point is placed by its true depth through the
// range image's camera, so the face's points must land in the north half.
TEST_F(EvaluationByCauseTest, TalliesTheCellsAndTheWorldModelAtEachPointsTrueDepth) {
  planner::WorldModel world_model(planner::WorldModelOptions{},
                                  planner::GridGeometry::Covering({-10, -14}, {30, 14}, 0.0, 0.2));
  const planner::GridGeometry& g = world_model.geometry();
  for (int iy = 0; iy < g.height; ++iy) {
    for (int ix = 0; ix < g.width; ++ix) {
      const Eigen::Vector2d c = g.CenterOf(ix, iy);
      if (std::abs(c.y()) <= 0.5) continue;  // the crate's row: neither
      world_model.AddObservation(c, c.y() > 0 ? 1.0f : 0.0f, EvidenceSource::kStereoGeometry);
    }
  }
  const perception::TraversabilityLearner learner(perception::PerceptionOptions{}, RobotDescription{});
  const RobotMapsAtView maps{&view_->depth_m, Intrinsics(), &learner, &world_model};
  const EvaluationScores s = Score(&maps);
  const ScoreTally& face = s.world_model_by_cause[static_cast<int>(TrueCause::kSlope)];
  const ScoreTally& drop = s.world_model_by_cause[static_cast<int>(TrueCause::kDrop)];
  const ScoreTally& face_cells = s.cells_by_cause[static_cast<int>(TrueCause::kSlope)];
  std::printf("[ figures  ] world model: faces %lld points, recall %.1f %%, %lld unknown; drops %lld points, recall "
              "%.1f %%, %lld called GROUND; cells: faces %lld unknown\n",
              static_cast<long long>(face.obstacle_points), face.obstacle_recall().value_or(-1),
              static_cast<long long>(face.unknown), static_cast<long long>(drop.obstacle_points),
              drop.obstacle_recall().value_or(-1), static_cast<long long>(drop.ground_for_obstacle),
              static_cast<long long>(face_cells.unknown));
  EXPECT_EQ(face.obstacle_points, Pixels(TrueCause::kSlope, 0, kW)) << "the same points as the windows'";
  EXPECT_GT(face.obstacle_recall().value_or(0.0), 99.0) << "the face's points land north of the line";
  EXPECT_LT(drop.obstacle_recall().value_or(100.0), 1.0) << "the ditch's points land south of it";
  EXPECT_GT(drop.ground_for_obstacle, 0.99 * drop.obstacle_points);
  EXPECT_EQ(face_cells.unknown, face_cells.obstacle_points) << "a learner that has seen nothing holds nothing";
  const nlohmann::json c = ScoresToJson(s)["obstacle_by_cause"];
  EXPECT_NEAR(c["slope"]["world_model"]["recall"].get<double>(), face.obstacle_recall().value(), 1e-9);
  EXPECT_TRUE(c["slope"]["learner_cells"]["recall"].is_number()) << c["slope"];
  EXPECT_NE(SummaryLine(s).find("cells 0.0 %, world model"), std::string::npos) << SummaryLine(s);
  const RobotMapsAtView no_depth;
  EXPECT_THROW(Score(&no_depth), std::invalid_argument) << "maps without a depth image";
}

TEST_F(EvaluationByCauseTest, JsonAndSummaryLineReportFacesAndDrops) {
  const EvaluationScores s = Score();
  const nlohmann::json j = ScoresToJson(s);
  ASSERT_TRUE(j.contains("obstacle_by_cause"));
  const nlohmann::json& c = j["obstacle_by_cause"];
  for (const char* cause : {"slope", "drop", "solid", "vegetation", "material"}) {
    ASSERT_TRUE(c.contains(cause)) << cause;
    EXPECT_TRUE(c[cause].contains("within_stereo") && c[cause].contains("stereo_obstacle_detection")) << cause;
  }
  EXPECT_EQ(c["slope"]["within_stereo"]["points"], Pixels(TrueCause::kSlope, 0, kW));
  EXPECT_NEAR(c["slope"]["within_stereo"]["recall"].get<double>(), 100.0, 1e-9);
  EXPECT_NEAR(c["drop"]["stereo_obstacle_detection"]["recall"].get<double>(), 0.0, 1e-9);
  EXPECT_TRUE(c["material"]["within_stereo"]["recall"].is_null());
  const std::string line = SummaryLine(s);
  EXPECT_NE(line.find(fmt::format("obstacle recall of steep faces 100.0 % of {}", Pixels(TrueCause::kSlope, 0, kW))),
            std::string::npos)
      << line;
  EXPECT_NE(line.find("of drops 0.0 % of"), std::string::npos) << line;
  const std::string md = CauseTableMarkdown(s);
  EXPECT_NE(md.find("| slope | "), std::string::npos) << md;
  EXPECT_NE(md.find("| drop | "), std::string::npos) << md;
}

}  // namespace
}  // namespace lagr::tools
