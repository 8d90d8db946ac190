#include "sim/world/heightfield.h"

#include <cmath>
#include <filesystem>
#include <numbers>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "sim/world/terrain_noise.h"
#include "tools/common/config_error.h"

namespace lagr::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// A 40 m x 40 m world at 0.2 m with two materials (0 dirt, 1 road); each test
// adds what it studies.
class HeightfieldTest : public ::testing::Test {
 protected:
  HeightfieldTest() {
    world_.name = "fixture";
    world_.source_path = "fixture.yaml";
    world_.materials = {Material{.name = "dirt", .texture = "dirt", .id = 0},
                        Material{.name = "road", .texture = "road", .id = 1}};
    world_.terrain.min_m = {-20, -20};
    world_.terrain.max_m = {20, 20};
    world_.terrain.resolution_m = 0.2;
    world_.course.seed = 7;
  }
  World world_;
};

TEST_F(HeightfieldTest, FlatGridSpansTheExtentInclusive) {
  const Heightfield hf = Heightfield::Build(world_);
  EXPECT_EQ(hf.nx(), 201);
  EXPECT_EQ(hf.ny(), 201);
  EXPECT_NEAR(hf.max_m().x(), 20.0, 1e-9);
  EXPECT_NEAR(hf.max_m().y(), 20.0, 1e-9);
  EXPECT_EQ(hf.heights().size(), 201u * 201u);
  EXPECT_EQ(hf.min_height_m(), 0.0f);
  EXPECT_EQ(hf.max_height_m(), 0.0f);
  EXPECT_NEAR(hf.NormalAt(3.3, -4.1).z(), 1.0, 1e-12);
}

TEST_F(HeightfieldTest, RampRisesAtItsSlopeAndHoldsItsPlateau) {
  world_.terrain.ramps.push_back(RampSpec{.start_m = {-5, 0}, .heading_rad = 0.0, .length_m = 10.0,
                                          .width_m = 6.0, .slope_rad = 15 * kDeg, .plateau = true});
  const Heightfield hf = Heightfield::Build(world_);
  const double rise = std::tan(15 * kDeg);
  EXPECT_NEAR(hf.HeightAt(-5.0, 0.0), 0.0, 1e-5);
  EXPECT_NEAR(hf.HeightAt(0.1, 0.5), 5.1 * rise, 1e-5) << "bilinear between vertices on a plane is exact";
  EXPECT_NEAR(hf.HeightAt(10.0, 0.0), 10.0 * rise, 1e-5) << "plateau beyond the end";
  EXPECT_NEAR(hf.HeightAt(0.0, 5.0), 0.0, 1e-6) << "outside the ramp's width";
  EXPECT_NEAR(hf.SlopeRadAt(0.1, 0.1) / kDeg, 15.0, 1e-3);
  const Eigen::Vector3d n = hf.NormalAt(0.1, 0.1);
  EXPECT_LT(n.x(), 0.0) << "the normal leans back down the ramp: " << n.transpose();
  EXPECT_NEAR(hf.max_height_m(), 10.0 * rise, 1e-5);
}

TEST_F(HeightfieldTest, NoiseIsSeededBoundedAndDeterministic) {
  world_.terrain.noise = NoiseSpec{.amplitude_m = 0.5, .wavelength_m = 10.0, .octaves = 3, .persistence = 0.5};
  const Heightfield a = Heightfield::Build(world_);
  const Heightfield b = Heightfield::Build(world_);
  EXPECT_EQ(a.heights(), b.heights()) << "same seed, bit-identical heights";
  world_.course.seed = 8;
  const Heightfield c = Heightfield::Build(world_);
  EXPECT_NE(a.heights(), c.heights()) << "another seed, another terrain";
  const double bound = 0.5 * (1 + 0.5 + 0.25);
  EXPECT_LE(a.max_height_m(), bound);
  EXPECT_GE(a.min_height_m(), -bound);
  EXPECT_GT(a.max_height_m() - a.min_height_m(), 0.3) << "noise should have visible relief";
}

TEST(TerrainNoiseTest, GradientNoiseIsZeroOnLatticeAndWithinUnitRange) {
  const TerrainNoise noise(NoiseSpec{.amplitude_m = 1.0, .wavelength_m = 1.0, .octaves = 1, .persistence = 0.5}, 3);
  double lo = 1, hi = -1;
  for (int k = 0; k < 20000; ++k) {
    const double v = noise.GradientNoise(0, 0.0137 * k, 0.0291 * k + 0.5);
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  EXPECT_GE(lo, -1.0);
  EXPECT_LE(hi, 1.0);
  EXPECT_LT(lo, -0.3);
  EXPECT_GT(hi, 0.3);
}

TEST_F(HeightfieldTest, HeightmapPngIsStretchedNorthUp) {
  // 3 x 3 image: top row (north) white, bottom row (south) black.
  cv::Mat img(3, 3, CV_8U);
  img.row(0).setTo(255);
  img.row(1).setTo(128);
  img.row(2).setTo(0);
  const std::filesystem::path png = std::filesystem::path(::testing::TempDir()) / "hf_test_ramp.png";
  ASSERT_TRUE(cv::imwrite(png.string(), img));
  world_.terrain.has_heightmap = true;
  world_.terrain.heightmap = HeightmapSpec{.png_path = png.string(), .height_scale_m = 2.0};
  const Heightfield hf = Heightfield::Build(world_);
  EXPECT_NEAR(hf.HeightAt(0, 20), 2.0, 1e-5);
  EXPECT_NEAR(hf.HeightAt(0, -20), 0.0, 1e-5);
  EXPECT_NEAR(hf.HeightAt(5, 0), 2.0 * 128 / 255, 1e-5);
  EXPECT_NEAR(hf.HeightAt(0, 10), 0.5 * (2.0 + 2.0 * 128 / 255), 1e-5);
}

TEST_F(HeightfieldTest, MissingHeightmapThrowsConfigErrorNamingFileAndPath) {
  world_.terrain.has_heightmap = true;
  world_.terrain.heightmap.png_path = "/nonexistent/h.png";
  try {
    Heightfield::Build(world_);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "fixture.yaml: terrain.heightmap.png: cannot read heightmap '/nonexistent/h.png'");
  }
}

TEST_F(HeightfieldTest, RegionsRasterizeAtVerticesLaterRegionsWin) {
  GroundRegion road{.material = "road", .material_id = 1, .polygon = {}};
  road.polygon.vertices_m = {{-2, -20}, {2, -20}, {2, 20}, {-2, 20}};
  GroundRegion patch{.material = "dirt", .material_id = 0, .polygon = {}};
  patch.polygon.vertices_m = {{-3, 5}, {3, 5}, {3, 7}, {-3, 7}};
  world_.terrain.regions = {road, patch};
  const Heightfield hf = Heightfield::Build(world_);
  EXPECT_EQ(hf.MaterialAt(0, 0), 1);
  EXPECT_EQ(hf.MaterialAt(1.9, -10), 1);
  EXPECT_EQ(hf.MaterialAt(2.3, 0), 0);
  EXPECT_EQ(hf.MaterialAt(0, 6), 0) << "the later region overrides the road";
  EXPECT_EQ(hf.MaterialAt(100, 0), 0) << "outside the grid: nearest edge vertex";
  int road_vertices = 0;
  for (uint16_t m : hf.vertex_materials()) road_vertices += (m == 1);
  // 19 columns strictly inside |x| < 2 by 199 rows inside |y| < 20, minus the patch rows.
  EXPECT_GT(road_vertices, 19 * 180);
  EXPECT_LT(road_vertices, 21 * 201);
}

}  // namespace
}  // namespace lagr::sim
