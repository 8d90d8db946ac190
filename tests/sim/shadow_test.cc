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
#include <optional>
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

// Seen from far away the terrain's chunks are coarse (here 0.8 m triangles)
// and the per-vertex read takes a coarse mip level, matched to them: the
// wall's shadow must stay a shadow, and the ground around it must get the
// same light on average as read per pixel.
TEST(ShadowFarTest, FarAwayThePerVertexReadKeepsTheShadowAndTheLightTheGroundGetsOnAverage) {
  const World w = WallWorld();
  const Heightfield hf = Heightfield::Build(w);
  testing::RenderedWorld per_vertex(w, OptionsFor({"PerVertex", 0.0}));
  Renderer per_pixel(w, hf, OptionsFor({"PerPixel", 1000.0}));
  Lighting light = w.course.lighting;
  light.shadows = true;
  // 20 m east of the wall, 8 m up, looking at the shadow's middle.
  const Eigen::Vector3d eye(20, 0, 8), target(1.1, 0, 0);
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  const Eigen::Vector3d z = (target - eye).normalized(), x = z.cross(Eigen::Vector3d::UnitZ()).normalized();
  X_WC.linear() << x, z.cross(x), z;
  X_WC.translation() = eye;
  const PinholeIntrinsics K = Intrinsics();
  auto grey_at = [&](const RenderedView& v, double x_m, double y_m) -> std::optional<double> {
    const Eigen::Vector3d p_C = X_WC.inverse() * Eigen::Vector3d(x_m, y_m, 0);
    const long u = std::lround(K.fx_px * p_C.x() / p_C.z() + K.cx_px), row = std::lround(K.fy_px * p_C.y() / p_C.z() + K.cy_px);
    if (u < 0 || row < 0 || u >= K.width || row >= K.height) return std::nullopt;
    const std::size_t i = (static_cast<std::size_t>(row) * v.rgb.width + static_cast<std::size_t>(u)) * 3;
    return (v.rgb.data[i] + v.rgb.data[i + 1] + v.rgb.data[i + 2]) / 3.0;
  };
  // Mean grey over the ground from the wall's face to 1 m past the shadow's
  // end, and 0.6 m past the wall's ends.
  auto region_mean = [&](const RenderedView& v) {
    double sum = 0;
    int n = 0;
    for (double x_m = 0.3; x_m <= 3.1; x_m += 0.1) {
      for (double y_m = -2.6; y_m <= 2.6; y_m += 0.1) {
        if (const auto g = grey_at(v, x_m, y_m)) {
          sum += *g;
          ++n;
        }
      }
    }
    EXPECT_GT(n, 1000);
    return sum / n;
  };
  per_vertex.renderer->SetLighting(light);
  per_pixel.SetLighting(light);
  const RenderedView vertex_view = per_vertex.renderer->Render(X_WC, K);
  const RenderedView pixel_view = per_pixel.Render(X_WC, K);
  EXPECT_GE(per_vertex.renderer->last_stats().terrain_chunks_drawn, 1);
  const double vertex_mean = region_mean(vertex_view), pixel_mean = region_mean(pixel_view);
  const double vertex_shadow = *grey_at(vertex_view, 1.1, 0), vertex_lit = *grey_at(vertex_view, 3.5, 0);
  fmt::print("from 20 m: region mean per vertex {:.1f}, per pixel {:.1f}; shadow's middle {:.1f} against lit {:.1f}\n",
             vertex_mean, pixel_mean, vertex_shadow, vertex_lit);
  EXPECT_NEAR(vertex_mean / pixel_mean, 1.0, 0.03);
  EXPECT_LT(vertex_shadow / vertex_lit, 0.7);
}

// Grass blades take the static shadow from their per-sun bake: blades in the
// wall's shadow (sun in the west) are darker than the same blades lit (sun
// as high in the east) and than the blades beyond the shadow under the same
// sun.
TEST(ShadowGrassTest, BladesInTheWallsShadowAreDarkAndBladesBeyondItAreLit) {
  World w = WallWorld();
  const uint16_t grass = testing::AddMaterial(w, "grass", "field_grass", {0.35, 0.5, 0.2}, TrueClass::kGround);
  VegetationPatch p;
  p.name = "grass";
  p.material = "grass";
  p.material_id = grass;
  p.blade_height_m = 0.3;
  p.density_per_m2 = 300;
  p.polygon.vertices_m = {{0.2, -1.5}, {4.5, -1.5}, {4.5, 1.5}, {0.2, 1.5}};
  w.vegetation.push_back(p);
  testing::RenderedWorld scene(w);
  const PinholeIntrinsics K = Intrinsics();
  // Mean grey of the grass pixels over the ground from x0 to x1, |y| < 1.2 m.
  auto grass_grey = [&](const RenderedView& v, double x0_m, double x1_m) {
    double sum = 0;
    int n = 0;
    for (int row = 0; row < K.height; ++row) {
      for (int u = 0; u < K.width; ++u) {
        const std::size_t i = static_cast<std::size_t>(row) * K.width + u;
        if (v.labels.material_id[i] != grass) continue;
        // The ray through the pixel, met at the blades' mid-height.
        const Eigen::Vector3d ray_C((u - K.cx_px) / K.fx_px, (row - K.cy_px) / K.fy_px, 1.0);
        const Eigen::Vector3d ray_W = CameraAbove().linear() * ray_C;
        const Eigen::Vector3d at = CameraAbove().translation() + ray_W * ((0.15 - CameraAbove().translation().z()) / ray_W.z());
        if (at.x() < x0_m || at.x() > x1_m || std::abs(at.y()) > 1.2) continue;
        sum += (v.rgb.data[3 * i] + v.rgb.data[3 * i + 1] + v.rgb.data[3 * i + 2]) / 3.0;
        ++n;
      }
    }
    EXPECT_GT(n, 300) << "grass pixels from x = " << x0_m << " to " << x1_m;
    return sum / std::max(n, 1);
  };
  Lighting west = w.course.lighting, east = w.course.lighting;
  west.shadows = east.shadows = true;
  east.sun_azimuth_rad = 0;
  scene.renderer->SetLighting(west);
  const RenderedView west_view = scene.renderer->Render(CameraAbove(), K);
  scene.renderer->SetLighting(east);
  const RenderedView east_view = scene.renderer->Render(CameraAbove(), K);
  const double shadowed = grass_grey(west_view, 0.4, 1.4), lit_here = grass_grey(east_view, 0.4, 1.4);
  const double beyond = grass_grey(west_view, 2.8, 4.2);
  fmt::print("grass by the wall: {:.1f} in its shadow, {:.1f} lit by a sun in the east; {:.1f} beyond the shadow\n",
             shadowed, lit_here, beyond);
  EXPECT_LT(shadowed / lit_here, 0.75);
  EXPECT_GT(shadowed / lit_here, 0.3);
  EXPECT_LT(shadowed / beyond, 0.75);
}

INSTANTIATE_TEST_SUITE_P(GroundReads, ShadowTest,
                         ::testing::Values(GroundRead{"PerPixel", 1000.0}, GroundRead{"PerVertex", 0.0}),
                         [](const ::testing::TestParamInfo<GroundRead>& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace lagr::sim
