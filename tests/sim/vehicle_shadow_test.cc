// The vehicle's own shadow (sim/render/shadow_caster.h): the chassis box of a
// vehicle standing at the origin facing east on flat dirt, seen by a camera
// on it (1 m up, looking 30 deg down ahead), under a sun 20 deg high. With the
// sun behind it (west), the box's shadow falls ahead, over the ground points
// whose sun ray meets the box: |y| < width / 2 and x up to the front top edge
// plus height / tan 20 deg. There it must darken the ground by the ratio the
// static shadow of a post in the same view gives (sky light over sky plus
// sun); everywhere else the image is byte for byte the one without a
// caster. A sun ahead puts no vehicle shadow in the view; an overcast sky
// weakens it as it weakens the static one; labels and depth never change.
#include <cmath>
#include <cstdint>
#include <memory>
#include <numbers>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "sim/render/renderer.h"
#include "sim/render/shadow_caster.h"
#include "tests/sim/render_test_helpers.h"
#include "vehicle/interface/robot_description.h"

namespace lagr::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180;
constexpr double kElevationRad = 20 * kDeg;
// A post whose static shadow (sun in the west) lies at y = kPostY, x from
// its east face on: the reference for the shadow ratio.
constexpr double kPostX = 3.2, kPostY = 1.4, kPostHalfM = 0.15, kPostHeightM = 1.2;

World PostWorld() {
  World w;
  w.name = "vehicle_shadow_test";
  testing::FlatDirtTerrain(w);
  const uint16_t post = testing::AddMaterial(w, "post", "wall", {0.55, 0.5, 0.48}, TrueClass::kObstacle);
  testing::AddBox(w, "post", post, {kPostX, kPostY}, {2 * kPostHalfM, 2 * kPostHalfM, kPostHeightM});
  w.course.seed = 5;
  w.course.lighting.sun_azimuth_rad = 180 * kDeg;
  w.course.lighting.sun_elevation_rad = kElevationRad;
  return w;
}

PinholeIntrinsics Intrinsics() { return testing::Intrinsics(320, 240); }

// The vehicle: at the origin, facing east (+x).
Eigen::Isometry3d VehiclePose() { return Eigen::Isometry3d::Identity(); }

// On the vehicle, 1 m up and 0.4 m ahead of its centre, looking ahead 30 deg
// down (optical frame: x right, y down, z forward).
Eigen::Isometry3d CameraPose() {
  const double p = 30 * kDeg;
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear().col(0) = Eigen::Vector3d(0, -1, 0);
  X.linear().col(1) = Eigen::Vector3d(-std::sin(p), 0, -std::cos(p));
  X.linear().col(2) = Eigen::Vector3d(std::cos(p), 0, -std::sin(p));
  X.translation() = Eigen::Vector3d(0.4, 0, 1.0);
  return VehiclePose() * X;
}

ShadowCaster Chassis() { return ChassisShadowCaster(RobotBody{}, VehiclePose()); }

// Where the chassis' shadow lies on level ground with the sun in the west at
// kElevationRad: x from the rear bottom edge's shadow to the front top edge's.
struct ShadowFootprint {
  double x_min_m, x_max_m, half_width_m;
};
ShadowFootprint ChassisFootprint() {
  const RobotBody b;
  const double front = 0.5 * b.length_m - b.bumper_depth_m, rear = -0.5 * b.length_m;
  return {rear + b.ground_clearance_m / std::tan(kElevationRad), front + b.height_m / std::tan(kElevationRad),
          0.5 * b.width_m};
}

// Shadowed over lit brightness of level ground, as the renderer's light
// mixes (renderer.cc: sky = ambient + overcast (1 - ambient) 0.6, sun =
// (1 - overcast)(1 - ambient)).
double ExpectedShadowRatio(double overcast) {
  const double a = RendererOptions().ambient;
  const double sky = a + overcast * (1 - a) * 0.6, sun = (1 - overcast) * (1 - a) * std::sin(kElevationRad);
  return sky / (sky + sun);
}

// The ground reads the static shadow per pixel here: the post's shadow, 0.3 m
// wide, is the reference for the vehicle's, and per vertex (the default) the
// terrain's 0.2 m vertices average it with the lit ground beside it.
RendererOptions PerPixelGroundShadow() {
  RendererOptions o;
  o.ground_shadow_fragment_m = 1000;
  return o;
}

class VehicleShadowTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scene_ = std::make_unique<testing::RenderedWorld>(PostWorld(), PerPixelGroundShadow());
  }
  static void TearDownTestSuite() { scene_.reset(); }
  static Lighting Light(bool shadows, double sun_azimuth_deg = 180, double overcast = 0.0) {
    Lighting l = scene_->world.course.lighting;
    l.shadows = shadows;
    l.overcast = overcast;
    l.sun_azimuth_rad = sun_azimuth_deg * kDeg;
    return l;
  }
  static RenderedView View(const Lighting& l, bool with_caster) {
    scene_->renderer->SetLighting(l);
    return scene_->renderer->Render(CameraPose(), Intrinsics(), std::nullopt, {},
                                    with_caster ? std::optional<ShadowCaster>(Chassis()) : std::nullopt);
  }
  // Mean grey (0..255) of a 7 x 7 pixel patch around the ground point (x, y).
  static double GreyAt(const RenderedView& view, double x_m, double y_m) {
    const PinholeIntrinsics K = Intrinsics();
    const Eigen::Vector3d p_C = CameraPose().inverse() * Eigen::Vector3d(x_m, y_m, 0);
    const int u0 = static_cast<int>(std::lround(K.fx_px * p_C.x() / p_C.z() + K.cx_px));
    const int v0 = static_cast<int>(std::lround(K.fy_px * p_C.y() / p_C.z() + K.cy_px));
    EXPECT_TRUE(u0 >= 3 && v0 >= 3 && u0 < K.width - 3 && v0 < K.height - 3) << x_m << ", " << y_m << " out of view";
    double sum = 0;
    int n = 0;
    for (int v = v0 - 3; v <= v0 + 3; ++v) {
      for (int u = u0 - 3; u <= u0 + 3; ++u) {
        sum += Grey(view, static_cast<std::size_t>(v) * view.rgb.width + u);
        ++n;
      }
    }
    return sum / n;
  }
  static double Grey(const RenderedView& view, std::size_t pixel) {
    const uint8_t* p = &view.rgb.data[pixel * 3];
    return (p[0] + p[1] + p[2]) / 3.0;
  }
  // The ground point a pixel sees (from its depth), or none off the ground.
  static std::optional<Eigen::Vector2d> GroundAt(const RenderedView& view, int u, int v) {
    const PinholeIntrinsics K = Intrinsics();
    const std::size_t i = static_cast<std::size_t>(v) * K.width + u;
    if (view.labels.material_id[i] != 0 || !std::isfinite(view.depth_m.data[i])) return std::nullopt;
    const double z = view.depth_m.data[i];
    const Eigen::Vector3d p_W =
        CameraPose() * Eigen::Vector3d((u - K.cx_px) / K.fx_px * z, (v - K.cy_px) / K.fy_px * z, z);
    if (std::abs(p_W.z()) > 0.02) return std::nullopt;
    return p_W.head<2>();
  }
  // The ground pixels well inside the predicted shadow must be darkened by
  // the expected ratio, and those well outside it not changed at all.
  static void ExpectTheChassisShadowAhead(const RenderedView& lit, const RenderedView& shadowed) {
    const ShadowFootprint f = ChassisFootprint();
    // The soft edge: a few cm square to the sun, stretched by 1 / sin(elevation)
    // along it on the ground; and a pixel's footprint.
    const double soft = RendererOptions().shadow_softness_m;
    const double margin_x = soft / std::sin(kElevationRad) + 0.05, margin_y = soft + 0.03;
    int inside = 0, outside = 0, outside_changed = 0;
    double ratio_sum = 0, ratio_min = 1e9, ratio_max = 0;
    const PinholeIntrinsics K = Intrinsics();
    for (int v = 0; v < K.height; ++v) {
      for (int u = 0; u < K.width; ++u) {
        const std::optional<Eigen::Vector2d> g = GroundAt(lit, u, v);
        if (!g) continue;
        const std::size_t i = static_cast<std::size_t>(v) * K.width + u;
        const double x = g->x(), y = std::abs(g->y());
        if (x > f.x_min_m + margin_x && x < f.x_max_m - margin_x && y < f.half_width_m - margin_y) {
          const double r = Grey(shadowed, i) / Grey(lit, i);
          ratio_sum += r;
          ratio_min = std::min(ratio_min, r);
          ratio_max = std::max(ratio_max, r);
          ++inside;
        } else if (x > f.x_max_m + margin_x || y > f.half_width_m + margin_y) {
          ++outside;
          for (int c = 0; c < 3; ++c) outside_changed += shadowed.rgb.data[i * 3 + c] != lit.rgb.data[i * 3 + c];
        }
      }
    }
    ASSERT_GT(inside, 1000) << "too few ground pixels in the predicted shadow";
    ASSERT_GT(outside, 10000);
    const double ratio = ratio_sum / inside;
    fmt::print("vehicle shadow: {} pixels inside (ratio mean {:.3f}, min {:.3f}, max {:.3f}; expected {:.3f}), "
               "{} outside with {} bytes changed\n",
               inside, ratio, ratio_min, ratio_max, ExpectedShadowRatio(0), outside, outside_changed);
    EXPECT_NEAR(ratio, ExpectedShadowRatio(0), 0.03);
    EXPECT_GT(ratio_min, ExpectedShadowRatio(0) - 0.1);
    EXPECT_LT(ratio_max, ExpectedShadowRatio(0) + 0.1);
    EXPECT_EQ(outside_changed, 0);
  }
  static std::unique_ptr<testing::RenderedWorld> scene_;
};
std::unique_ptr<testing::RenderedWorld> VehicleShadowTest::scene_;

TEST(ShadowCasterTest, TheChassisBoxIsThePhysicsMainBoxAtTheVehiclePose) {
  RobotBody b;
  Eigen::Isometry3d X_WV = Eigen::Isometry3d::Identity();
  X_WV.linear() = Eigen::AngleAxisd(90 * kDeg, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X_WV.translation() = Eigen::Vector3d(5, 2, 1);
  const ShadowCaster c = ChassisShadowCaster(b, X_WV);
  EXPECT_NEAR(c.half_extents_m.x(), 0.5 * (b.length_m - b.bumper_depth_m), 1e-12);
  EXPECT_NEAR(c.half_extents_m.y(), 0.5 * b.width_m, 1e-12);
  EXPECT_NEAR(c.half_extents_m.z(), 0.5 * (b.height_m - b.ground_clearance_m), 1e-12);
  // Centre: behind V's origin by half the bumper, halfway up the chassis; V's x is north here.
  const Eigen::Vector3d expected(5, 2 - 0.5 * b.bumper_depth_m, 1 + 0.5 * (b.height_m + b.ground_clearance_m));
  EXPECT_NEAR((c.X_WB.translation() - expected).norm(), 0.0, 1e-12) << c.X_WB.translation().transpose();
  EXPECT_NEAR((c.X_WB.linear() - X_WV.linear()).norm(), 0.0, 1e-12);
}

TEST_F(VehicleShadowTest, WithTheSunBehindTheChassisShadowLiesAheadWhereTheGeometrySays) {
  const RenderedView lit = View(Light(true), false), shadowed = View(Light(true), true);
  ExpectTheChassisShadowAhead(lit, shadowed);
  const ShadowFootprint f = ChassisFootprint();

  // The same ratio as the post's static shadow in this view: the post's
  // shadowed ground over the same ground lit by a sun as high in the east.
  const double post_shadow = GreyAt(lit, kPostX + 0.8, kPostY);
  const double post_lit = GreyAt(View(Light(true, 0), false), kPostX + 0.8, kPostY);
  const double vehicle_shadow = GreyAt(shadowed, 1.6, 0), vehicle_lit = GreyAt(lit, 1.6, 0);
  fmt::print("static shadow ratio {:.3f} ({:.1f} / {:.1f}), vehicle shadow ratio {:.3f} ({:.1f} / {:.1f})\n",
             post_shadow / post_lit, post_shadow, post_lit, vehicle_shadow / vehicle_lit, vehicle_shadow, vehicle_lit);
  EXPECT_NEAR(vehicle_shadow / vehicle_lit, post_shadow / post_lit, 0.03);

  // The far edge along y = 0: where the shadowed over lit profile (the
  // texture cancels) crosses halfway between the shadow's ratio and 1.
  const double mid = 0.5 * (ExpectedShadowRatio(0) + 1);
  double edge_m = NAN;
  for (double x = 1.6; x < f.x_max_m + 0.5; x += 0.01) {
    if (GreyAt(shadowed, x, 0) / GreyAt(lit, x, 0) > mid) {
      edge_m = x;
      break;
    }
  }
  fmt::print("far edge at x = {:.2f} m (geometry: {:.2f} m)\n", edge_m, f.x_max_m);
  EXPECT_NEAR(edge_m, f.x_max_m, 0.06);
}

// The caster is tested only in the draw calls its shadow may reach
// (Renderer::Draw); with terrain chunks 0.4 m a side the shadow spans many,
// and must still be whole and nowhere else.
TEST_F(VehicleShadowTest, OnlyTheDrawsItsShadowMayReachTestTheCasterAndTheShadowIsWholeAcrossThem) {
  RendererOptions options = PerPixelGroundShadow();
  options.terrain_chunk_cells = 2;
  Renderer fine(scene_->world, scene_->heightfield, options);
  fine.SetLighting(Light(true));
  const RenderedView lit = fine.Render(CameraPose(), Intrinsics());
  EXPECT_EQ(fine.last_stats().caster_draws, 0);
  const RenderedView shadowed = fine.Render(CameraPose(), Intrinsics(), std::nullopt, {}, Chassis());
  const RenderStats stats = fine.last_stats();
  fmt::print("{} terrain chunks drawn, {} draws test the caster\n", stats.terrain_chunks_drawn, stats.caster_draws);
  // The shadow, about 2 m by 0.7 m, covers at least 5 by 2 chunks; the
  // region tested is its box grown and swept, some tens of chunks at most.
  EXPECT_GE(stats.caster_draws, 10);
  EXPECT_LT(stats.caster_draws, stats.terrain_chunks_drawn / 4);
  ExpectTheChassisShadowAhead(lit, shadowed);
  fine.SetLighting(Light(false));
  fine.Render(CameraPose(), Intrinsics(), std::nullopt, {}, Chassis());
  EXPECT_EQ(fine.last_stats().caster_draws, 0) << "a light without shadows tests no caster";
}

TEST_F(VehicleShadowTest, ASunAheadCastsNoVehicleShadowIntoTheForwardView) {
  const RenderedView without = View(Light(true, 0), false), with = View(Light(true, 0), true);
  int changed = 0;
  for (std::size_t i = 0; i < with.rgb.data.size(); ++i) changed += with.rgb.data[i] != without.rgb.data[i];
  EXPECT_EQ(changed, 0) << "bytes changed by the caster with the sun ahead";
}

TEST_F(VehicleShadowTest, AnOvercastSkyWeakensItAsItWeakensTheStaticShadow) {
  for (double overcast : {0.5, 1.0}) {
    const RenderedView lit = View(Light(true, 180, overcast), false), shadowed = View(Light(true, 180, overcast), true);
    const double vehicle = GreyAt(shadowed, 1.6, 0) / GreyAt(lit, 1.6, 0);
    const double post = GreyAt(lit, kPostX + 0.8, kPostY) / GreyAt(View(Light(true, 0, overcast), false), kPostX + 0.8, kPostY);
    fmt::print("overcast {}: vehicle shadow ratio {:.3f}, static {:.3f}, expected {:.3f}\n", overcast, vehicle, post,
               ExpectedShadowRatio(overcast));
    EXPECT_NEAR(vehicle, ExpectedShadowRatio(overcast), 0.03) << "overcast " << overcast;
    EXPECT_NEAR(vehicle, post, 0.03) << "overcast " << overcast;
    if (overcast == 1.0) {
      EXPECT_EQ(lit.rgb.data, shadowed.rgb.data) << "a full overcast leaves no shadow";
    }
  }
}

TEST_F(VehicleShadowTest, WithoutShadowsTheCasterChangesNothing) {
  const RenderedView without = View(Light(false), false), with = View(Light(false), true);
  EXPECT_EQ(with.rgb.data, without.rgb.data);
}

TEST_F(VehicleShadowTest, TheCasterNeverChangesLabelsOrDepthAndTheSameInputGivesTheSameBytes) {
  const RenderedView without = View(Light(true), false), a = View(Light(true), true);
  EXPECT_EQ(a.labels.material_id, without.labels.material_id);
  EXPECT_EQ(a.labels.true_class, without.labels.true_class);
  EXPECT_EQ(a.depth_m.data, without.depth_m.data);
  EXPECT_NE(a.rgb.data, without.rgb.data);
  const RenderedView b = View(Light(true), true);
  EXPECT_EQ(a.rgb.data, b.rgb.data);
  Renderer other(scene_->world, scene_->heightfield, PerPixelGroundShadow());
  other.SetLighting(Light(true));
  const RenderedView c = other.Render(CameraPose(), Intrinsics(), std::nullopt, {}, Chassis());
  EXPECT_EQ(a.rgb.data, c.rgb.data);
  // A view without a caster after one with it is the plain view again.
  EXPECT_EQ(View(Light(true), false).rgb.data, without.rgb.data);
}

}  // namespace
}  // namespace lagr::sim
