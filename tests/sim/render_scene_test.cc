// Vegetation cores (sim/render/render_scene.h): the opacity rule, the band/core
// selection of blades, the core's footprint, and that a cored brush wall looks
// to the cameras as the full one does (labels, colour statistics, depth).
#include "sim/render/render_scene.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <map>
#include <utility>

#include <gtest/gtest.h>

#include "sim/world/heightfield.h"
#include "sim/world/polygon.h"
#include "sim/render/renderer.h"
#include "tests/sim/render_test_helpers.h"

namespace lagr::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Flat dirt, one impassable brush patch (an L, so not convex) and one passable
// tall-grass patch as dense.
World BrushWorld(double density = 500, double height = 1.2) {
  World w;
  w.name = "core_test";
  auto add = [&](const std::string& name, const std::string& texture, Eigen::Vector3d rgb, TrueClass c) {
    return testing::AddMaterial(w, name, texture, rgb, c);
  };
  testing::FlatDirtTerrain(w);
  const uint16_t brush = add("brush", "brush", {0.2, 0.3, 0.1}, TrueClass::kObstacle);
  const uint16_t grass = add("tall_grass", "tall_grass", {0.45, 0.52, 0.22}, TrueClass::kGround);
  VegetationPatch b;
  b.name = "bushes";
  b.material = "brush";
  b.material_id = brush;
  b.passable = false;
  b.blade_height_m = height;
  b.density_per_m2 = density;
  b.polygon.vertices_m = {{3, -4}, {9, -4}, {9, 6}, {6, 6}, {6, 0}, {3, 0}};
  w.vegetation.push_back(b);
  VegetationPatch g = b;
  g.name = "grass";
  g.material = "tall_grass";
  g.material_id = grass;
  g.passable = true;
  g.polygon.vertices_m = {{-9, -9}, {-3, -9}, {-3, -3}, {-9, -3}};
  w.vegetation.push_back(g);
  w.course.seed = 11;
  return w;
}

TEST(VegetationCoreTest, OpticalDepthIsDensityTimesMeanProjectedWidthAndFallsWithHeight) {
  // At the ground every blade is present at full width: density * w * 2/pi.
  EXPECT_NEAR(VegetationOpticalDepthPerM(500, 0.05, 1.2, 0.0), 500 * 0.05 * 2 / kPi, 1e-9);
  EXPECT_NEAR(VegetationOpticalDepthPerM(250, 0.05, 1.2, 0.5), 0.5 * VegetationOpticalDepthPerM(500, 0.05, 1.2, 0.5), 1e-9);
  double previous = 1e9;
  for (double z = 0; z < 1.4; z += 0.05) {
    const double l = VegetationOpticalDepthPerM(500, 0.05, 1.2, z);
    EXPECT_LT(l, previous) << "z " << z;
    previous = l;
  }
  // No blade reaches above 1.15 x the nominal height.
  EXPECT_EQ(VegetationOpticalDepthPerM(500, 0.05, 1.2, 1.2 * 1.15), 0.0);
}

TEST(VegetationCoreTest, CoreTopIsTheLastHeightWhereTheBandIsOpaque) {
  const World w = BrushWorld();
  const VegetationCoreOptions o;
  const double z = VegetationCoreHeightM(w.vegetation[0], 0.05, 1.0, o);
  ASSERT_GT(z, o.min_height_m);
  EXPECT_LT(z, 1.2) << "under the nominal blade height";
  EXPECT_LE(std::exp(-VegetationOpticalDepthPerM(500, 0.05, 1.2, z) * o.band_m), o.max_transmission);
  EXPECT_GT(std::exp(-VegetationOpticalDepthPerM(500, 0.05, 1.2, z + 0.01) * o.band_m), o.max_transmission);
  // Passable grass (the robot drives into it) and sparse brush get no core.
  EXPECT_EQ(VegetationCoreHeightM(w.vegetation[1], 0.05, 1.0, o), 0.0);
  EXPECT_EQ(VegetationCoreHeightM(BrushWorld(40).vegetation[0], 0.05, 1.0, o), 0.0);
  // Thinning by max_blades thins the brush too: a lower core.
  EXPECT_LT(VegetationCoreHeightM(w.vegetation[0], 0.05, 0.5, o), z);
  VegetationCoreOptions off;
  off.enabled = false;
  EXPECT_EQ(VegetationCoreHeightM(w.vegetation[0], 0.05, 1.0, off), 0.0);
}

TEST(VegetationCoreTest, BandKeepsEveryBladeOffTheCoreAndTheCoreStaysInsideTheBand) {
  const World w = BrushWorld();
  const Heightfield hf = Heightfield::Build(w);
  VegetationCoreOptions off;
  off.enabled = false;
  const VegetationScene full = BuildVegetation(w, hf, 4.0, 3'000'000, off);
  const VegetationCoreOptions on_options;
  const VegetationScene cored = BuildVegetation(w, hf, 4.0, 3'000'000, on_options);
  ASSERT_FALSE(cored.cores.empty());
  EXPECT_TRUE(full.cores.empty());
  EXPECT_EQ(static_cast<int64_t>(cored.blades.size()) + cored.blades_dropped, static_cast<int64_t>(full.blades.size()));
  EXPECT_GT(cored.blades_dropped, static_cast<int64_t>(full.blades.size()) / 10);
  const Polygon& poly = w.vegetation[0].polygon;
  auto on_core = [&](const BladeInstance& b) {
    for (const VegetationCoreBox& c : cored.cores) {
      if (b.base[0] >= c.min_m.x() && b.base[0] <= c.max_m.x() && b.base[1] >= c.min_m.y() && b.base[1] <= c.max_m.y()) {
        return true;
      }
    }
    return false;
  };
  std::map<std::pair<float, float>, BladeInstance> kept;
  for (const BladeInstance& b : cored.blades) kept[{b.base[0], b.base[1]}] = b;
  int boundary = 0, grass = 0, interior = 0, tops = 0;
  for (const BladeInstance& b : full.blades) {
    const Eigen::Vector2d p(b.base[0], b.base[1]);
    const auto it = kept.find({b.base[0], b.base[1]});
    const bool is_kept = it != kept.end();
    if (!PointInPolygon(poly, p)) {
      ++grass;  // the passable patch keeps all of its blades, unchanged
      ASSERT_TRUE(is_kept) << "grass blade at " << p.transpose() << " dropped";
      EXPECT_EQ(0, std::memcmp(&b, &it->second, sizeof(b))) << "grass blade at " << p.transpose() << " changed";
      continue;
    }
    if (DistanceToBoundary(poly, p) < on_options.band_m) {
      ++boundary;
      EXPECT_TRUE(is_kept) << "band blade at " << p.transpose() << " dropped";
    }
    if (!on_core(b)) {
      // Off the core: drawn whole and exactly as without cores.
      ASSERT_TRUE(is_kept) << "blade at " << p.transpose() << " off the core dropped";
      EXPECT_EQ(0, std::memcmp(&b, &it->second, sizeof(b))) << "blade at " << p.transpose() << " changed";
      continue;
    }
    ++interior;
    if (!is_kept) continue;
    // On the core: only the top, from 5 cm under the core top, broadened.
    ++tops;
    const BladeInstance& t = it->second;
    const double ts = t.shape[3], h = t.base[3], a = 0.3 * t.shape[1] * t.shape[1];
    EXPECT_GT(ts, 0.0);
    EXPECT_NEAR(h * (ts - a * ts * ts), cored.core_height_m.at(0) - 0.05, 1e-4) << "blade at " << p.transpose();
    EXPECT_NEAR(t.shape[2], b.shape[2] / std::sqrt(on_options.interior_fraction), 1e-5);
  }
  EXPECT_EQ(tops, cored.interior_tops);
  EXPECT_NEAR(tops, on_options.interior_fraction * interior, 0.05 * on_options.interior_fraction * interior);
  EXPECT_GT(boundary, 2000);
  EXPECT_GT(grass, 10000);
  // Every point of every core box (sampled on an 11 x 11 grid) is inside the
  // patch and at least band_m from its boundary; tops follow the rule's height.
  const double z_c = cored.core_height_m.at(0);
  EXPECT_EQ(cored.core_height_m.at(1), 0.0);
  for (const VegetationCoreBox& c : cored.cores) {
    EXPECT_EQ(c.patch, 0);
    EXPECT_LE(c.max_m.x() - c.min_m.x(), on_options.max_box_m + 1e-9);
    EXPECT_LE(c.max_m.y() - c.min_m.y(), on_options.max_box_m + 1e-9);
    EXPECT_NEAR(c.top_z_m - c.base_z_m, z_c + 0.05, 1e-9);
    for (int i = 0; i <= 10; ++i) {
      for (int j = 0; j <= 10; ++j) {
        const Eigen::Vector2d p = c.min_m + Eigen::Vector2d(i / 10.0, j / 10.0).cwiseProduct(c.max_m - c.min_m);
        EXPECT_TRUE(PointInPolygon(poly, p)) << p.transpose();
        EXPECT_GE(DistanceToBoundary(poly, p), on_options.band_m - 1e-9) << p.transpose();
        EXPECT_LE(c.top_z_m, hf.HeightAt(p.x(), p.y()) + z_c + 1e-9) << p.transpose();
      }
    }
  }
  VegetationCoreOptions bad;
  bad.band_m = -1;
  EXPECT_THROW(bad.Validate(), ConfigError);
}

// Camera at p looking along yaw (from east, CCW), pitched down.
Eigen::Isometry3d Camera(const Eigen::Vector3d& p, double yaw_deg, double pitch_down_deg) {
  const double yaw = yaw_deg * kPi / 180, pitch = pitch_down_deg * kPi / 180;
  const Eigen::Vector3d z(std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw), -std::sin(pitch));
  const Eigen::Vector3d x(std::sin(yaw), -std::cos(yaw), 0);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear().col(0) = x;
  X.linear().col(1) = z.cross(x);
  X.linear().col(2) = z;
  X.translation() = p;
  return X;
}

struct BrushStats {
  int pixels = 0;          // labelled brush
  double grey_mean = 0;    // of brush pixels
  double grey_std = 0;
  double depth_median = 0;
};

BrushStats Stats(const RenderedView& v, uint16_t brush) {
  BrushStats s;
  std::vector<double> depth;
  double sum = 0, sum2 = 0;
  for (size_t i = 0; i < v.labels.material_id.size(); ++i) {
    if (v.labels.material_id[i] != brush) continue;
    const double g = (v.rgb.data[3 * i] + v.rgb.data[3 * i + 1] + v.rgb.data[3 * i + 2]) / 3.0;
    sum += g;
    sum2 += g * g;
    depth.push_back(v.depth_m.data[i]);
    ++s.pixels;
  }
  if (s.pixels == 0) return s;
  s.grey_mean = sum / s.pixels;
  s.grey_std = std::sqrt(std::max(0.0, sum2 / s.pixels - s.grey_mean * s.grey_mean));
  std::nth_element(depth.begin(), depth.begin() + depth.size() / 2, depth.end());
  s.depth_median = depth[depth.size() / 2];
  return s;
}

TEST(VegetationCoreTest, CoredBrushWallLooksLikeTheFullOne) {
  unsetenv("DISPLAY");
  const World w = BrushWorld();
  const Heightfield hf = Heightfield::Build(w);
  RendererOptions with, without;
  without.vegetation_cores.enabled = false;
  Renderer cored(w, hf, with), full(w, hf, without);
  ASSERT_GT(cored.vegetation_core_boxes(), 0);
  PinholeIntrinsics K;
  K.width = 320;
  K.height = 240;
  K.fx_px = K.fy_px = 0.5 * 320 / std::tan(0.5 * 65 * kPi / 180);
  K.cx_px = 159.5;
  K.cy_px = 119.5;
  const uint16_t brush = w.material("brush").id;
  // The rig's mast height and pitch (vehicle/lagr.yaml): facing the wall from
  // 1.5 m and 5 m, facing its corner, and level.
  struct Pose {
    Eigen::Vector3d p;
    double yaw, pitch;
  };
  for (const Pose& pose : {Pose{{1.5, -2, 1.05}, 0, 22}, Pose{{-2, -2, 1.05}, 0, 22}, Pose{{1.5, 3, 1.05}, -30, 22},
                           Pose{{1.5, -2, 1.05}, 0, 0}}) {
    const Eigen::Isometry3d X = Camera(pose.p, pose.yaw, pose.pitch);
    const RenderedView a = full.Render(X, K), b = cored.Render(X, K);
    int same_class = 0;
    for (size_t i = 0; i < a.labels.true_class.size(); ++i) same_class += a.labels.true_class[i] == b.labels.true_class[i];
    const double agree = static_cast<double>(same_class) / a.labels.true_class.size();
    const BrushStats sa = Stats(a, brush), sb = Stats(b, brush);
    const std::string where = "camera at " + std::to_string(pose.p.x()) + ", " + std::to_string(pose.p.y()) + " yaw " +
                              std::to_string(pose.yaw) + " pitch " + std::to_string(pose.pitch);
    ASSERT_GT(sa.pixels, 5000) << where;
    // Not all: the ragged top edge over the core is drawn by other (broadened,
    // fewer) tips. Tolerances set from the measured worst case at the defaults
    // (agreement 97.2 %, brush pixels -2.9 %, grey -2.3 %, std +5 %, depth +1 %).
    EXPECT_GT(agree, 0.965) << where << ": true classes agree on " << agree;
    EXPECT_NEAR(sb.pixels, sa.pixels, 0.04 * sa.pixels) << where;
    EXPECT_NEAR(sb.grey_mean, sa.grey_mean, 0.03 * sa.grey_mean) << where;
    EXPECT_NEAR(sb.grey_std, sa.grey_std, 0.10 * sa.grey_std) << where;
    EXPECT_NEAR(sb.depth_median, sa.depth_median, 0.05 * sa.depth_median) << where;
    std::printf("%s: classes agree %.4f, brush px %d/%d, grey %.1f/%.1f, std %.1f/%.1f, depth median %.2f/%.2f m\n",
                where.c_str(), agree, sa.pixels, sb.pixels, sa.grey_mean, sb.grey_mean, sa.grey_std, sb.grey_std,
                sa.depth_median, sb.depth_median);
  }
}

}  // namespace
}  // namespace lagr::sim
