#include "sim/render/renderer.h"

#include <array>
#include <chrono>
#include <cmath>
#include <memory>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <future>
#include <vector>

#include <fmt/format.h>

#include <gtest/gtest.h>

#include "sim/render/gl_context.h"
#include "sim/world/heightfield.h"
#include "sim/render/render_scene.h"
#include "sim/truth/ground_truth.h"
#include "sim/world/world_loader.h"
#include "tests/sim/render_test_helpers.h"

namespace lagr::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A flat 40 m x 40 m dirt world with, in front of a camera at the origin
// looking east: a 1 m box at x = 10, an orange fence north-east, a passable
// tall-grass patch and an impassable brush patch to the south.
World TestWorld() {
  World w;
  w.name = "render_test";
  auto add = [&](const std::string& name, const std::string& texture, Eigen::Vector3d rgb, TrueClass c) {
    return testing::AddMaterial(w, name, texture, rgb, c);
  };
  testing::FlatDirtTerrain(w);
  const uint16_t wall = add("wall", "wall", {0.55, 0.5, 0.48}, TrueClass::kObstacle);
  const uint16_t fence = add("fence", "fence", {0.95, 0.45, 0.08}, TrueClass::kObstacle);
  const uint16_t grass = add("tall_grass", "tall_grass", {0.45, 0.52, 0.22}, TrueClass::kGround);
  const uint16_t brush = add("brush", "brush", {0.2, 0.3, 0.1}, TrueClass::kObstacle);
  testing::AddBox(w, "box", wall, {10, 0}, {1, 1, 1});
  SolidObstacle f;
  f.name = "fence";
  f.kind = SolidKind::kFence;
  f.position_m = {0, 8};
  f.yaw_rad = 0;
  f.size_m = {6, 0.05, 1.0};
  f.material = "fence";
  f.material_id = fence;
  w.solids.push_back(f);
  auto patch = [&](const std::string& name, uint16_t mat, bool passable, double x0, double y0) {
    VegetationPatch p;
    p.name = name;
    p.material = w.materials[mat].name;
    p.material_id = mat;
    p.passable = passable;
    p.blade_height_m = 0.8;
    p.density_per_m2 = 300;
    p.polygon.vertices_m = {{x0, y0}, {x0 + 3, y0}, {x0 + 3, y0 + 3}, {x0, y0 + 3}};
    w.vegetation.push_back(p);
  };
  patch("grass", grass, true, 3, -8);
  patch("bushes", brush, false, 8, -8);
  w.course.seed = 5;
  return w;
}

using testing::Intrinsics;

// Camera at p looking along yaw (from east, CCW), pitched down by pitch.
Eigen::Isometry3d Camera(const Eigen::Vector3d& p, double yaw_deg, double pitch_down_deg) {
  const double yaw = yaw_deg * kPi / 180, pitch = pitch_down_deg * kPi / 180;
  const Eigen::Vector3d z(std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw), -std::sin(pitch));
  const Eigen::Vector3d x(std::sin(yaw), -std::cos(yaw), 0);
  Eigen::Matrix3d R;
  R.col(0) = x;
  R.col(1) = z.cross(x);
  R.col(2) = z;
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = R;
  X.translation() = p;
  return X;
}

class RendererTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scene_ = std::make_unique<testing::RenderedWorld>(TestWorld());
    world_ = &scene_->world;
    heightfield_ = &scene_->heightfield;
    renderer_ = scene_->renderer.get();
  }
  static void TearDownTestSuite() { scene_.reset(); }
  static RenderedView View(double yaw_deg, double pitch_deg, int w = 320, int h = 240, double z = 0.5) {
    return renderer_->Render(Camera({0, 0, z}, yaw_deg, pitch_deg), Intrinsics(w, h));
  }
  static std::unique_ptr<testing::RenderedWorld> scene_;
  static World* world_;
  static Heightfield* heightfield_;
  static Renderer* renderer_;
};
std::unique_ptr<testing::RenderedWorld> RendererTest::scene_;
World* RendererTest::world_ = nullptr;
Heightfield* RendererTest::heightfield_ = nullptr;
Renderer* RendererTest::renderer_ = nullptr;

TEST_F(RendererTest, SamePoseGivesByteIdenticalImages) {
  const RenderedView a = View(-20, 15);
  const RenderedView b = View(-20, 15);
  Renderer other(*world_, *heightfield_);
  const RenderedView c = other.Render(Camera({0, 0, 0.5}, -20, 15), Intrinsics(320, 240));
  EXPECT_EQ(a.rgb.data, b.rgb.data);
  EXPECT_EQ(a.rgb.data, c.rgb.data);
  EXPECT_EQ(a.labels.material_id, c.labels.material_id);
  EXPECT_EQ(0, std::memcmp(a.depth_m.data.data(), c.depth_m.data.data(), a.depth_m.data.size() * sizeof(float)));
}

// Views in flight: several drawn before any is read back give the pixels of
// one Render each, read back in any order, of any size.
TEST_F(RendererTest, ViewsInFlightGiveTheRenderedPixels) {
  const std::array<double, 3> yaws = {-20, 0, 25};
  std::vector<RenderedView> one_by_one;
  for (double yaw : yaws) one_by_one.push_back(View(yaw, 15));
  const RenderedView small = View(10, 10, 160, 120);
  for (int k = 0; k < 3; ++k) renderer_->Draw(k, Camera({0, 0, 0.5}, yaws[k], 15), Intrinsics(320, 240));
  renderer_->Draw(3, Camera({0, 0, 0.5}, 10, 10), Intrinsics(160, 120));
  const RenderedView third = renderer_->ReadBack(2);  // out of order
  const RenderedView first = renderer_->ReadBack(0);
  const RenderedView fourth = renderer_->ReadBack(3);
  const RenderedView second = renderer_->ReadBack(1);
  const std::array<const RenderedView*, 3> in_flight = {&first, &second, &third};
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(in_flight[k]->rgb.data, one_by_one[k].rgb.data) << "view " << k;
    EXPECT_EQ(in_flight[k]->labels.true_class, one_by_one[k].labels.true_class) << "view " << k;
    EXPECT_EQ(0, std::memcmp(in_flight[k]->depth_m.data.data(), one_by_one[k].depth_m.data.data(),
                             one_by_one[k].depth_m.data.size() * sizeof(float)))
        << "view " << k;
  }
  EXPECT_NE(first.rgb.data, second.rgb.data) << "the views must differ for the comparison to mean anything";
  EXPECT_EQ(fourth.rgb.width, 160);
  EXPECT_EQ(fourth.rgb.data, small.rgb.data);
}

TEST_F(RendererTest, ReadingBackAnUndrawnSlotIsAnError) {
  EXPECT_THROW(renderer_->ReadBack(0), std::logic_error);
  EXPECT_THROW(renderer_->ReadBack(Renderer::kMaxDrawSlots), std::logic_error);
}

TEST_F(RendererTest, DrawingASlotInFlightOrOutOfRangeIsAnError) {
  renderer_->Draw(1, Camera({0, 0, 0.5}, 0, 15), Intrinsics(320, 240));
  EXPECT_THROW(renderer_->Draw(1, Camera({0, 0, 0.5}, 0, 15), Intrinsics(320, 240)), std::logic_error);
  EXPECT_THROW(renderer_->Draw(Renderer::kMaxDrawSlots, Camera({0, 0, 0.5}, 0, 15), Intrinsics(320, 240)),
               std::invalid_argument);
  EXPECT_EQ(renderer_->ReadBack(1).rgb.width, 320);
  EXPECT_EQ(View(0, 15).rgb.width, 320) << "the renderer works on after the errors";
}

// The GL lock is held while views are in flight, so another context cannot
// draw until they are read back; and they are read back on the drawing thread.
TEST_F(RendererTest, ViewsInFlightHoldTheGlLock) {
  renderer_->Draw(0, Camera({0, 0, 0.5}, 0, 15), Intrinsics(320, 240));
  std::future<void> other = std::async(std::launch::async, [] { const auto gl = LockGl(); });
  EXPECT_EQ(other.wait_for(std::chrono::milliseconds(200)), std::future_status::timeout)
      << "another thread took the GL lock while a view was in flight";
  EXPECT_THROW(std::async(std::launch::async, [] { renderer_->ReadBack(0); }).get(), std::logic_error);
  EXPECT_EQ(renderer_->ReadBack(0).rgb.width, 320);
  EXPECT_EQ(other.wait_for(std::chrono::seconds(30)), std::future_status::ready) << "the lock was not given back";
}

TEST_F(RendererTest, BoxDepthWithinOnePercent) {
  // The box's front face is the plane x = 9.5, seen head-on: depth 9.5 m.
  const RenderedView v = View(0, 0);
  int box_pixels = 0;
  double worst = 0;
  for (size_t i = 0; i < v.labels.material_id.size(); ++i) {
    if (v.labels.material_id[i] != world_->material("wall").id) continue;
    ++box_pixels;
    worst = std::max(worst, std::abs(v.depth_m.data[i] - 9.5) / 9.5);
  }
  EXPECT_GT(box_pixels, 500);
  EXPECT_LT(worst, 0.01) << "worst relative depth error " << worst << " over " << box_pixels << " px";
}

TEST_F(RendererTest, BoxLabelsWhereItsFaceProjects) {
  const PinholeIntrinsics K = Intrinsics(320, 240);
  const RenderedView v = View(0, 0);
  // Front face corners (x = 9.5, y = +-0.5, z in [0, 1]) in the camera at z = 0.5.
  const double u_left = K.cx_px - K.fx_px * 0.5 / 9.5, u_right = K.cx_px + K.fx_px * 0.5 / 9.5;
  const double v_top = K.cy_px - K.fy_px * 0.5 / 9.5, v_bottom = K.cy_px + K.fy_px * 0.5 / 9.5;
  int inside = 0, obstacle_inside = 0, outside_box = 0;
  for (int r = 0; r < K.height; ++r) {
    for (int c = 0; c < K.width; ++c) {
      const bool is_box = v.labels.material_id[v.labels.index(c, r)] == world_->material("wall").id;
      if (c > u_left + 1 && c < u_right - 1 && r > v_top + 1 && r < v_bottom - 1) {
        ++inside;
        obstacle_inside += is_box && v.labels.true_class[v.labels.index(c, r)] == TrueClass::kObstacle;
      } else if (c < u_left - 1 || c > u_right + 1 || r < v_top - 1 || r > v_bottom + 1) {
        outside_box += is_box;
      }
    }
  }
  EXPECT_EQ(obstacle_inside, inside) << "face spans u " << u_left << ".." << u_right << " v " << v_top << ".." << v_bottom;
  EXPECT_EQ(outside_box, 0);
}

TEST_F(RendererTest, SkyIsNoneAndInfinitelyFar) {
  const RenderedView v = View(0, 0);
  for (int c = 0; c < v.labels.width; ++c) {
    const size_t i = v.labels.index(c, 5);
    EXPECT_EQ(v.labels.true_class[i], TrueClass::kNone) << "column " << c;
    EXPECT_EQ(v.labels.material_id[i], kSkyMaterialId) << "column " << c;
    EXPECT_TRUE(std::isinf(v.depth_m.data[i])) << "column " << c << " depth " << v.depth_m.data[i];
  }
  // Below the horizon the flat ground is dirt, at depth h / tan(angle below the axis).
  const PinholeIntrinsics K = Intrinsics(320, 240);
  const int row = 200;
  const double expected = 0.5 * K.fy_px / (row - K.cy_px);
  const size_t i = v.labels.index(40, row);
  EXPECT_EQ(v.labels.material_id[i], world_->material("dirt").id);
  EXPECT_EQ(v.labels.true_class[i], TrueClass::kGround);
  EXPECT_NEAR(v.depth_m.data[i], expected, 0.01 * expected);
}

TEST_F(RendererTest, FenceLooksOrange) {
  // Look north at the fence 8 m away.
  const RenderedView v = View(90, 0);
  int fence = 0, orange = 0;
  for (size_t i = 0; i < v.labels.material_id.size(); ++i) {
    if (v.labels.material_id[i] != world_->material("fence").id) continue;
    ++fence;
    const double r = v.rgb.data[i * 3], g = v.rgb.data[i * 3 + 1], b = v.rgb.data[i * 3 + 2];
    orange += r > 1.4 * g && g > 1.5 * b && r > 60;
  }
  EXPECT_GT(fence, 2000);
  EXPECT_GT(orange, 0.9 * fence) << orange << " of " << fence << " fence pixels are orange";
}

TEST_F(RendererTest, PassableGrassIsGroundBrushIsObstacle) {
  // Look south-east and down at both patches.
  const RenderedView v = View(-50, 25, 320, 240, 1.2);
  const uint16_t grass = world_->material("tall_grass").id, brush = world_->material("brush").id;
  int grass_px = 0, grass_ground = 0, brush_px = 0, brush_obstacle = 0;
  for (size_t i = 0; i < v.labels.material_id.size(); ++i) {
    if (v.labels.material_id[i] == grass) {
      ++grass_px;
      grass_ground += v.labels.true_class[i] == TrueClass::kGround;
    } else if (v.labels.material_id[i] == brush) {
      ++brush_px;
      brush_obstacle += v.labels.true_class[i] == TrueClass::kObstacle;
    }
  }
  EXPECT_GT(grass_px, 1000);
  EXPECT_GT(brush_px, 1000);
  EXPECT_EQ(grass_ground, grass_px);
  EXPECT_EQ(brush_obstacle, brush_px);
}

TEST_F(RendererTest, VegetationIsCulledOutsideTheView) {
  View(-50, 25);
  const int64_t toward = renderer_->last_stats().blades_drawn;
  View(130, 25);  // looking away from both patches
  EXPECT_GT(toward, 1000);
  EXPECT_EQ(renderer_->last_stats().blades_drawn, 0);
  // Every stem is placed at the file's density; the brush patch's interior
  // ones stand on its opaque core and are not drawn (sim/render/render_scene.h).
  EXPECT_GT(renderer_->blades_dropped_for_cores(), 0);
  EXPECT_NEAR(static_cast<double>(renderer_->blade_count() + renderer_->blades_dropped_for_cores()), 2 * 9 * 300,
              0.1 * 2 * 9 * 300);
}

TEST_F(RendererTest, RendersAt640x480) {
  const RenderedView v = View(0, 0, 640, 480);
  ASSERT_EQ(v.rgb.width, 640);
  ASSERT_EQ(v.rgb.height, 480);
  EXPECT_EQ(v.rgb.data.size(), 640u * 480u * 3u);
  int box = 0;
  for (uint16_t id : v.labels.material_id) box += id == world_->material("wall").id;
  // Four times the pixels of the 320x240 view of the same face.
  const double side_px = 2 * Intrinsics(640, 480).fx_px * 0.5 / 9.5;
  EXPECT_NEAR(box, side_px * side_px, 0.1 * side_px * side_px);
}

TEST_F(RendererTest, TerrainMeshIsTheHeightfield) {
  // Full detail: every heightfield vertex, at its exact height.
  const TerrainMesh mesh = BuildTerrainMesh(*heightfield_, 32, 0.3);
  ASSERT_FALSE(mesh.chunks.empty());
  int checked = 0;
  for (const TerrainMesh::Chunk& c : mesh.chunks) {
    const float* v = &mesh.vertices[static_cast<size_t>(c.base_vertex[0]) * 6];
    const double res = heightfield_->resolution_m();
    const long cols = std::lround((c.box.max().x() - c.box.min().x()) / res) + 1;
    const long rows = std::lround((c.box.max().y() - c.box.min().y()) / res) + 1;
    for (long k = 0; k < cols * rows; ++k, v += 6) {
      const int i = static_cast<int>(std::lround((v[0] - heightfield_->min_m().x()) / heightfield_->resolution_m()));
      const int j = static_cast<int>(std::lround((v[1] - heightfield_->min_m().y()) / heightfield_->resolution_m()));
      ASSERT_EQ(v[2], heightfield_->vertex_height_m(i, j)) << "vertex " << i << ", " << j;
      ++checked;
    }
  }
  EXPECT_GE(checked, heightfield_->nx() * heightfield_->ny());
}

TEST(RendererOptionsTest, ValidateNamesFieldAndValue) {
  const auto error_of = [](const RendererOptions& o) {
    try {
      o.Validate();
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  RendererOptions o;
  o.far_m = 0.01;
  EXPECT_EQ(error_of(o), "renderer: far_m (0.01) must exceed near_m (0.05)");
  RendererOptions blades;
  blades.texture_size_px = 100;
  EXPECT_EQ(error_of(blades), "renderer.texture_size_px: 100 is not a power of two");
}

}  // namespace
}  // namespace lagr::sim

namespace lagr::sim {
namespace {

// Appearance statistics of each built-in material as the learner sees them
// (Shneier et al. §3.1: colour ratios, intensity, fine texture), measured on
// rendered patches seen from 1.5 m straight down. docs/cameras.md's table is
// this test's output.
struct Appearance {
  std::string name;
  TrueClass true_class = TrueClass::kGround;
  double r_over_g = 0, g_over_b = 0, intensity = 0, fine_texture = 0;
};

std::vector<Appearance> MeasureBuiltinAppearance() {
  const std::vector<std::string> names = {"dirt",  "road", "mown_grass", "field_grass", "leaf_litter", "tall_grass", "brush",
                                          "bark",  "canopy", "fence",    "rock",        "wall",        "bale"};
  std::string regions;
  for (size_t k = 0; k < names.size(); ++k) {
    const double x0 = -39 + 6.0 * k;
    regions += fmt::format("    - {{material: {}, polygon: [[{}, -3], [{}, -3], [{}, 3], [{}, 3]]}}\n", names[k], x0, x0 + 6, x0 + 6, x0);
  }
  const World world = LoadWorldFromString("name: appearance\nterrain:\n  min: [-40, -5]\n  max: [40, 5]\n  resolution_m: 0.2\n"
                                          "  base_material: dirt\n  regions:\n" + regions +
                                          "course: {start: [-38, -4], goal: [38, -4], seed: 9}\n",
                                          "appearance.yaml");
  const Heightfield hf = Heightfield::Build(world);
  Renderer renderer(world, hf);
  std::vector<Appearance> out;
  for (size_t k = 0; k < names.size(); ++k) {
    const double x = -36 + 6.0 * k;
    const RenderedView v = renderer.Render(Camera({x, 0, 1.5}, 0, 90), Intrinsics(320, 240));
    Appearance a;
    a.name = names[k];
    a.true_class = world.material(names[k]).true_class;
    double r = 0, g = 0, b = 0, fine = 0;
    const int n = v.rgb.width * v.rgb.height;
    auto I = [&](int u, int row) {
      const uint8_t* p = &v.rgb.data[(static_cast<size_t>(row) * v.rgb.width + u) * 3];
      return (p[0] + p[1] + p[2]) / 3.0;
    };
    for (int i = 0; i < n; ++i) {
      r += v.rgb.data[i * 3];
      g += v.rgb.data[i * 3 + 1];
      b += v.rgb.data[i * 3 + 2];
    }
    for (int row = 0; row < v.rgb.height; ++row) {
      for (int u = 0; u + 1 < v.rgb.width; ++u) fine += std::abs(I(u + 1, row) - I(u, row));
    }
    a.r_over_g = r / g;
    a.g_over_b = g / b;
    a.intensity = (r + g + b) / (3.0 * 255.0 * n);
    a.fine_texture = fine / (255.0 * v.rgb.height * (v.rgb.width - 1));
    out.push_back(a);
  }
  return out;
}

bool Distinguishable(const Appearance& a, const Appearance& b) {
  return std::abs(a.r_over_g - b.r_over_g) > 0.08 || std::abs(a.g_over_b - b.g_over_b) > 0.15 ||
         std::abs(a.intensity - b.intensity) > 0.05 ||
         std::max(a.fine_texture, b.fine_texture) > 1.3 * std::min(a.fine_texture, b.fine_texture);
}

// One truth: every terrain pixel takes the class the true map gives the place
// it shows, whatever the cause: here a 35° ramp (grass, a GROUND material, but
// too steep), the footprint of a box and a brush patch, all in view.
TEST(RendererLabelsTest, GroundPixelsTakeTheTrueMapsClass) {
  unsetenv("DISPLAY");
  const World world = LoadWorldFromString(R"(
name: steep_ramp
terrain:
  min: [-10, -12]
  max: [22, 12]
  base_material: field_grass
  ramps:
    - {start: [7, 0], heading_deg: 0, length_m: 4, width_m: 10, slope_deg: 35}
vegetation:
  - {name: thicket, passable: false, polygon: [[3, -4], [5, -4], [5, -2], [3, -2]], blade_height_m: 0.3, density_per_m2: 15}
obstacles:
  - {kind: box, name: crate, position: [4, 2], size: [0.5, 0.5, 0.3]}
course: {start: [-5, 0], goal: [20, 0], seed: 4}
)", "steep_ramp.yaml");
  const Heightfield hf = Heightfield::Build(world);
  const TrueMap truth = TrueMap::Build(world, hf);
  Renderer renderer(world, hf);
  const PinholeIntrinsics K = Intrinsics(320, 240, 80);
  const Eigen::Isometry3d X_WC = Camera({0, 0, 1.5}, 0, 12);
  const RenderedView v = renderer.Render(X_WC, K);
  const uint16_t grass = world.material("field_grass").id;
  int ground_px = 0, agree = 0, slope_px = 0, slope_obstacle = 0, other_cause_obstacle = 0;
  for (int r = 0; r < K.height; ++r) {
    for (int c = 0; c < K.width; ++c) {
      const size_t i = v.labels.index(c, r);
      if (v.labels.material_id[i] != grass) continue;  // the terrain (blades and box have their own)
      const double z = v.depth_m.data[i];
      const Eigen::Vector3d p_W = X_WC * Eigen::Vector3d((c - K.cx_px) / K.fx_px * z, (r - K.cy_px) / K.fy_px * z, z);
      const auto cell = truth.CellAt(p_W.x(), p_W.y());
      ASSERT_TRUE(cell.has_value());
      ++ground_px;
      const TrueClass map_class = truth.cell_class(cell->x(), cell->y());
      agree += v.labels.true_class[i] == map_class;
      const TrueCause cause = truth.cell_cause(cell->x(), cell->y());
      if (cause == TrueCause::kSlope) {
        ++slope_px;
        slope_obstacle += v.labels.true_class[i] == TrueClass::kObstacle;
      } else if (cause == TrueCause::kSolid || cause == TrueCause::kVegetation) {
        other_cause_obstacle += v.labels.true_class[i] == TrueClass::kObstacle;
      }
    }
  }
  std::printf("[ figures  ] %d terrain px, %d agree with the true map; %d on >25 deg ground (%d OBSTACLE); "
              "%d OBSTACLE by a solid's or brush's cell\n",
              ground_px, agree, slope_px, slope_obstacle, other_cause_obstacle);
  EXPECT_GT(ground_px, 30000);
  EXPECT_GT(slope_px, 5000);  // the face fills a good part of the view
  // Pixels within millimetres of a cell edge may fall either side.
  EXPECT_GE(agree, 0.999 * ground_px);
  EXPECT_GE(slope_obstacle, 0.999 * slope_px);
  EXPECT_GT(other_cause_obstacle, 500);
}

TEST(MaterialAppearanceTest, GroundAndObstacleMaterialsDifferInTheLearnersStatistics) {
  const std::vector<Appearance> table = MeasureBuiltinAppearance();
  std::printf("| material | truth | R/G | G/B | intensity | fine texture |\n|---|---|---|---|---|---|\n");
  for (const Appearance& a : table) {
    std::printf("| %s | %s | %.2f | %.2f | %.3f | %.4f |\n", a.name.c_str(),
                a.true_class == TrueClass::kGround ? "GROUND" : "OBSTACLE", a.r_over_g, a.g_over_b, a.intensity, a.fine_texture);
  }
  // Lit by the sun: flat dirt at its albedo times (ambient + (1 - ambient) sin(elevation)).
  const double dirt_albedo = (0.46 + 0.37 + 0.26) / 3, light = 0.4 + 0.6 * std::sin(Lighting().sun_elevation_rad);
  EXPECT_NEAR(table[0].intensity, dirt_albedo * light, 0.1 * dirt_albedo * light);
  for (const Appearance& a : table) {
    for (const Appearance& b : table) {
      if (a.true_class != TrueClass::kGround || b.true_class != TrueClass::kObstacle) continue;
      EXPECT_TRUE(Distinguishable(a, b)) << a.name << " vs " << b.name << ": R/G " << a.r_over_g << " / " << b.r_over_g
                                         << ", G/B " << a.g_over_b << " / " << b.g_over_b << ", I " << a.intensity << " / "
                                         << b.intensity << ", fine " << a.fine_texture << " / " << b.fine_texture;
    }
  }
}

}  // namespace
}  // namespace lagr::sim
