// Cast shadows (sim/render/renderer.h): a wall 2 m tall on flat dirt, seen
// from straight above, under a sun 45 deg high. Its shadow must lie on the
// side away from the sun and reach 2 m from the wall (height / tan 45 deg);
// shadowed ground gets the sky's light only, so its brightness over lit
// ground is ambient / (ambient + (1 - ambient) sin 45 deg); an overcast sky
// removes the shadow; labels never change. Each holds with the terrain
// reading the ground's baked visibility per pixel and per vertex.
#include <cmath>
#include <map>
#include <memory>
#include <cstdlib>
#include <numbers>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "sim/render/renderer.h"
#include "sim/world/heightfield.h"
#include "tests/sim/render_test_helpers.h"

namespace lagr::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180;
constexpr double kWallHeightM = 2.0;
constexpr double kWallHalfThicknessM = 0.1;

// A wall 4 m long along north at x = 0 on flat dirt; the sun in the west.
World WallWorld() {
  World w;
  w.name = "shadow_test";
  testing::FlatDirtTerrain(w);
  const uint16_t wall = testing::AddMaterial(w, "wall", "wall", {0.55, 0.5, 0.48}, TrueClass::kObstacle);
  testing::AddBox(w, "wall", wall, {0, 0}, {2 * kWallHalfThicknessM, 4, kWallHeightM});
  w.course.seed = 9;
  w.course.lighting.sun_azimuth_rad = 180 * kDeg;  // west
  w.course.lighting.sun_elevation_rad = 45 * kDeg;
  return w;
}

PinholeIntrinsics Intrinsics() { return testing::Intrinsics(320, 240); }

// 8 m above (1, 0), looking straight down, image x toward south.
Eigen::Isometry3d CameraAbove() {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear().col(0) = Eigen::Vector3d(0, -1, 0);
  X.linear().col(1) = Eigen::Vector3d(-1, 0, 0);
  X.linear().col(2) = Eigen::Vector3d(0, 0, -1);
  X.translation() = Eigen::Vector3d(1, 0, 8);
  return X;
}

// Where the terrain reads the ground's static shadow: `ground_shadow_fragment_m`
// 1000 reads it per pixel everywhere, 0 per vertex everywhere.
struct GroundRead {
  const char* name;
  double fragment_m;
};

RendererOptions OptionsFor(const GroundRead& read) {
  RendererOptions o;
  o.ground_shadow_fragment_m = read.fragment_m;
  return o;
}

class ShadowTest : public ::testing::TestWithParam<GroundRead> {
 protected:
  static void SetUpTestSuite() {
    scene_ = std::make_unique<testing::RenderedWorld>(WallWorld());
    world_ = &scene_->world;
    heightfield_ = &scene_->heightfield;
  }
  static void TearDownTestSuite() {
    renderers_.clear();
    scene_.reset();
  }
  void SetUp() override {
    std::unique_ptr<Renderer>& r = renderers_[GetParam().name];
    if (!r) r = std::make_unique<Renderer>(*world_, *heightfield_, OptionsFor(GetParam()));
    renderer_ = r.get();
  }
  static Lighting Light(bool shadows, double overcast = 0.0, double sun_azimuth_deg = 180) {
    Lighting l = world_->course.lighting;
    l.shadows = shadows;
    l.overcast = overcast;
    l.sun_azimuth_rad = sun_azimuth_deg * kDeg;
    return l;
  }
  RenderedView View(const Lighting& l) const {
    renderer_->SetLighting(l);
    return renderer_->Render(CameraAbove(), Intrinsics());
  }
  // Mean grey (0..255) of a 9 x 9 pixel patch around the ground point (x, y).
  static double GreyAt(const RenderedView& view, double x_m, double y_m) {
    const PinholeIntrinsics K = Intrinsics();
    const Eigen::Vector3d p_C = CameraAbove().inverse() * Eigen::Vector3d(x_m, y_m, 0);
    const int u0 = static_cast<int>(std::lround(K.fx_px * p_C.x() / p_C.z() + K.cx_px));
    const int v0 = static_cast<int>(std::lround(K.fy_px * p_C.y() / p_C.z() + K.cy_px));
    double sum = 0;
    int n = 0;
    for (int row = v0 - 4; row <= v0 + 4; ++row) {
      for (int u = u0 - 4; u <= u0 + 4; ++u) {
        const std::size_t i = (static_cast<std::size_t>(row) * view.rgb.width + u) * 3;
        sum += (view.rgb.data[i] + view.rgb.data[i + 1] + view.rgb.data[i + 2]) / 3.0;
        ++n;
      }
    }
    return sum / n;
  }
  static std::unique_ptr<testing::RenderedWorld> scene_;
  static World* world_;
  static Heightfield* heightfield_;
  static std::map<std::string, std::unique_ptr<Renderer>> renderers_;
  Renderer* renderer_ = nullptr;
};
std::unique_ptr<testing::RenderedWorld> ShadowTest::scene_;
World* ShadowTest::world_ = nullptr;
Heightfield* ShadowTest::heightfield_ = nullptr;
std::map<std::string, std::unique_ptr<Renderer>> ShadowTest::renderers_;

// Shadowed over lit brightness of level ground: sky light over sky plus sun.
double ExpectedShadowRatio() {
  const double a = RendererOptions().ambient;
  return a / (a + (1 - a) * std::sin(45 * kDeg));
}

TEST_P(ShadowTest, TheWallsShadowLiesAwayFromTheSunAndReachesHeightOverTanElevation) {
  const RenderedView v = View(Light(true));
  const double lit_west = GreyAt(v, -1.5, 0), lit_east = GreyAt(v, 3.0, 0);
  const double shadow = GreyAt(v, 1.1, 0);
  EXPECT_NEAR(lit_east / lit_west, 1.0, 0.08) << "lit east " << lit_east << ", lit west " << lit_west;
  // The same place lit, by a sun as high in the east: the texture cancels.
  const double lit_here = GreyAt(View(Light(true, 0.0, 0)), 1.1, 0);
  EXPECT_NEAR(shadow / lit_here, ExpectedShadowRatio(), 0.04) << "shadow " << shadow << ", lit " << lit_here;
  // The shadow's far edge: where the brightness profile along y = 0 crosses
  // halfway between shadow and light; the geometry says at 0.1 + 2 / tan 45.
  const double mid = 0.5 * (shadow + lit_east);
  double edge_m = NAN;
  for (double x = 1.0; x < 3.0; x += 0.02) {
    if (GreyAt(v, x, 0) > mid) {
      edge_m = x;
      break;
    }
  }
  EXPECT_NEAR(edge_m, kWallHalfThicknessM + kWallHeightM / std::tan(45 * kDeg), 0.15);
  // Beyond the wall's ends (4 m long, the sun square to it) the ground is lit.
  EXPECT_NEAR(GreyAt(v, 1.1, 2.6) / lit_east, 1.0, 0.08);
}

TEST_P(ShadowTest, ASunInTheEastCastsTheShadowWest) {
  const double shadowed = GreyAt(View(Light(true, 0.0, 0)), -1.1, 0);
  const double lit = GreyAt(View(Light(true, 0.0, 180)), -1.1, 0);
  EXPECT_NEAR(shadowed / lit, ExpectedShadowRatio(), 0.04) << "east sun " << shadowed << ", west sun " << lit;
}

TEST_P(ShadowTest, AnOvercastSkyRemovesTheShadow) {
  const RenderedView v = View(Light(true, 1.0));
  const double shadow_place = GreyAt(v, 1.1, 0), lit_place = GreyAt(v, 3.0, 0);
  EXPECT_NEAR(shadow_place / lit_place, 1.0, 0.06) << shadow_place << " vs " << lit_place;
}

TEST_P(ShadowTest, ShadowsNeverChangeLabelsOrDepth) {
  const RenderedView plain = View(Light(false)), shadowed = View(Light(true));
  EXPECT_EQ(plain.labels.true_class, shadowed.labels.true_class);
  EXPECT_EQ(plain.labels.material_id, shadowed.labels.material_id);
  EXPECT_EQ(plain.depth_m.data, shadowed.depth_m.data);
  EXPECT_NE(plain.rgb.data, shadowed.rgb.data);
}

TEST_P(ShadowTest, SameWorldAndLightGiveTheSameBytesAndTurningShadowsOffRestoresTheImage) {
  const RenderedView before = View(Light(false));
  const RenderedView a = View(Light(true));
  Renderer other(*world_, *heightfield_, OptionsFor(GetParam()));
  other.SetLighting(Light(true));
  const RenderedView b = other.Render(CameraAbove(), Intrinsics());
  EXPECT_EQ(a.rgb.data, b.rgb.data);
  const RenderedView after = View(Light(false));
  EXPECT_EQ(before.rgb.data, after.rgb.data);
}

TEST_P(ShadowTest, ASunFromTheOtherSideRedrawsTheShadowMap) {
  const RenderedView west_sun = View(Light(true, 0.0, 180));
  const RenderedView east_sun = View(Light(true, 0.0, 0));
  const RenderedView west_again = View(Light(true, 0.0, 180));
  EXPECT_NE(west_sun.rgb.data, east_sun.rgb.data);
  EXPECT_EQ(west_sun.rgb.data, west_again.rgb.data);
}

INSTANTIATE_TEST_SUITE_P(GroundReads, ShadowTest,
                         ::testing::Values(GroundRead{"PerPixel", 1000.0}, GroundRead{"PerVertex", 0.0}),
                         [](const ::testing::TestParamInfo<GroundRead>& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace lagr::sim
