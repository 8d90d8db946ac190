#include "sim/ground_truth.h"

#include <cmath>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "sim/world_loader.h"

namespace lagr::sim {
namespace {

// A 30 m x 20 m fixture: a fence along x = 0, a brush thicket, a tall-grass
// meadow, a tree, a gravel region of obstacle class, and ramps of 15 and 35
// degrees.
constexpr const char* kFixture = R"(
name: truth_fixture
materials:
  - {name: slab, texture: rock, color: [0.4, 0.4, 0.4], class: obstacle}
terrain:
  min: [-15, -10]
  max: [15, 10]
  resolution_m: 0.2
  base_material: dirt
  ramps:
    - {start: [-14, -9], heading_deg: 0, length_m: 4, width_m: 3, slope_deg: 15, plateau: false}
    - {start: [8, -9], heading_deg: 0, length_m: 4, width_m: 3, slope_deg: 35, plateau: false}
  regions:
    - {material: slab, polygon: [[10, 6], [12, 6], [12, 8], [10, 8]]}
vegetation:
  - {name: thicket, passable: false, polygon: [[3, 2], [7, 2], [7, 6], [3, 6]]}
  - {name: meadow, passable: true, polygon: [[3, -6], [7, -6], [7, -2], [3, -2]]}
obstacles:
  - {kind: fence, name: barrier, from: [0, -5], to: [0, 5]}
  - {kind: tree, name: elm, position: [-6, 5], trunk_diameter_m: 0.5}
course: {start: [-10, 0], goal: [12, 0]}
)";

class GroundTruthTest : public ::testing::Test {
 protected:
  GroundTruthTest()
      : world_(LoadWorldFromString(kFixture, "truth_fixture.yaml")),
        heightfield_(Heightfield::Build(world_)),
        map_(TrueMap::Build(world_, heightfield_)) {}
  World world_;
  Heightfield heightfield_;
  TrueMap map_;
};

TEST_F(GroundTruthTest, CoversTheTerrainAtTheDefaultCellSize) {
  EXPECT_EQ(map_.width(), 150);
  EXPECT_EQ(map_.height(), 100);
  EXPECT_DOUBLE_EQ(map_.cell_m(), 0.2);
  EXPECT_EQ(map_.TrueClassAt(-10, 0), TrueClass::kGround);
  EXPECT_EQ(map_.TrueClassAt(-16, 0), TrueClass::kNone) << "outside the map";
  EXPECT_FALSE(map_.MaterialIdAt(0, 11).has_value());
  EXPECT_EQ(map_.MaterialIdAt(-10, 0), world_.material("dirt").id);
}

TEST_F(GroundTruthTest, ThinFenceIsAnUnbrokenLineOfObstacleCells) {
  for (double y = -4.95; y <= 4.95; y += 0.05) {
    ASSERT_EQ(map_.TrueClassAt(0.0, y), TrueClass::kObstacle) << "gap in the fence at y = " << y;
  }
  EXPECT_EQ(map_.MaterialIdAt(0.0, 0.0), world_.material("fence").id);
  EXPECT_EQ(map_.TrueClassAt(0.3, 0.0), TrueClass::kGround) << "one cell beside the fence";
  EXPECT_EQ(map_.TrueClassAt(0.0, 5.5), TrueClass::kGround) << "beyond the fence's end";
  const auto c = map_.CellAt(0.0, 0.0);
  ASSERT_TRUE(c);
  EXPECT_EQ(map_.cell_cause(c->x(), c->y()), TrueCause::kSolid);
}

TEST_F(GroundTruthTest, BrushIsObstacleGrassIsGroundWithItsMaterial) {
  EXPECT_EQ(map_.TrueClassAt(5, 4), TrueClass::kObstacle);
  EXPECT_EQ(map_.MaterialIdAt(5, 4), world_.material("brush").id);
  EXPECT_EQ(map_.TrueClassAt(5, -4), TrueClass::kGround);
  EXPECT_EQ(map_.MaterialIdAt(5, -4), world_.material("tall_grass").id);
  // The thicket's area in cells matches its polygon (16 m^2 = 400 cells) to the boundary row.
  int thicket = 0;
  for (int j = 0; j < map_.height(); ++j)
    for (int i = 0; i < map_.width(); ++i) thicket += map_.cell_cause(i, j) == TrueCause::kVegetation;
  EXPECT_NEAR(thicket, 400, 40);
}

TEST_F(GroundTruthTest, TreeTrunkAndObstacleMaterialRegionAreObstacles) {
  EXPECT_EQ(map_.TrueClassAt(-6, 5), TrueClass::kObstacle);
  EXPECT_EQ(map_.MaterialIdAt(-6, 5), world_.material("bark").id);
  EXPECT_EQ(map_.TrueClassAt(-6, 5.6), TrueClass::kGround) << "canopy overhead is not an obstacle";
  EXPECT_EQ(map_.TrueClassAt(11, 7), TrueClass::kObstacle);
  const auto c = map_.CellAt(11, 7);
  EXPECT_EQ(map_.cell_cause(c->x(), c->y()), TrueCause::kMaterial);
}

TEST_F(GroundTruthTest, SlopesSteeperThan25DegreesAreObstacles) {
  EXPECT_EQ(map_.TrueClassAt(-12, -9), TrueClass::kGround) << "15 degree ramp";
  EXPECT_EQ(map_.TrueClassAt(10, -9), TrueClass::kObstacle) << "35 degree ramp";
  const auto c = map_.CellAt(10, -9);
  EXPECT_EQ(map_.cell_cause(c->x(), c->y()), TrueCause::kSlope);
  const TrueMap lenient = TrueMap::Build(world_, heightfield_, TrueMapOptions{.cell_m = 0.2, .max_slope_deg = 40});
  EXPECT_EQ(lenient.TrueClassAt(10, -9), TrueClass::kGround) << "with a 40 degree limit";
}

TEST_F(GroundTruthTest, PngIsNorthUpObstaclesDark) {
  const std::vector<uint8_t> png = EncodeTrueMapPng(map_, world_);
  const cv::Mat img = cv::imdecode(png, cv::IMREAD_COLOR);
  ASSERT_EQ(img.cols, map_.width());
  ASSERT_EQ(img.rows, map_.height());
  auto pixel_at = [&](double x, double y) {
    const auto c = map_.CellAt(x, y);
    const cv::Vec3b p = img.at<cv::Vec3b>(map_.height() - 1 - c->y(), c->x());
    return (p[0] + p[1] + p[2]) / 3.0;
  };
  EXPECT_LT(pixel_at(5, 4), 60.0) << "brush dark";
  EXPECT_GT(pixel_at(-10, 0), 150.0) << "dirt light";
  EXPECT_LT(pixel_at(0, 0), 90.0) << "fence dark";
}

TEST(TrueMapOptionsTest, RejectsNonPositiveCell) {
  EXPECT_THROW(TrueMapOptions{.cell_m = 0.0}.Validate(), std::invalid_argument);
  EXPECT_THROW(TrueMapOptions{.max_slope_deg = 90.0}.Validate(), std::invalid_argument);
}

}  // namespace
}  // namespace lagr::sim
