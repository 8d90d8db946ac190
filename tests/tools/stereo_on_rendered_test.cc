// Real stereo (SGBM) on rendered pairs of textured ground, against the
// renderer's own depth: the camera goals' figures (median range error between 2 m and
// 6 m under 5 %, at least 80 % of those ground pixels with a disparity).
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "perception/stereo/stereo_range.h"
#include "sim/world/heightfield.h"
#include "sim/render/procedural_texture.h"
#include "sim/render/render_stereo.h"
#include "sim/render/renderer.h"
#include "sim/world/world_loader.h"
#include "vehicle/model/camera_rig_config.h"

namespace lagr {
namespace {

sim::World GroundWorld(const std::string& material) {
  return sim::LoadWorldFromString(fmt::format(R"(
name: ground_{0}
terrain: {{min: [-30, -30], max: [30, 30], resolution_m: 0.2, base_material: {0},
          noise: {{amplitude_m: 0.05, wavelength_m: 8}}}}
course: {{start: [0, 0], goal: [10, 0], seed: 3}}
)", material), "stereo_on_rendered_test.yaml");
}

struct StereoFigures {
  int band_pixels = 0;
  double valid_fraction = 0;
  double median_error = 0;  // relative
};

// Renders pair `pair` of the default rig from a vehicle at the origin, runs the
// given stereo mode, and compares range with the truth on ground between 2 m and 6 m.
StereoFigures Measure(const std::string& material, perception::StereoMode mode, int pair = 0) {
  const sim::World world = GroundWorld(material);
  const sim::Heightfield hf = sim::Heightfield::Build(world);
  sim::Renderer renderer(world, hf);
  const vehicle::CameraRigConfig rig;
  const StereoPairModel model = rig.PairModel(pair);
  const Eigen::Isometry3d X_WV = sim::StandingPose(hf, 0, 0, 0);
  const sim::StereoRenderResult r = sim::RenderStereoFrame(renderer, X_WV, model, pair, 0.0,
                                                           {rig.noise_sigma, rig.exposure_gain}, 42, true);
  perception::StereoOptions options;
  options.mode = mode;
  perception::StereoRange stereo(options);
  const perception::RangeImage range = stereo.ComputeRange(r.frame, X_WV);
  const PinholeIntrinsics& K = model.intrinsics;
  StereoFigures f;
  std::vector<double> errors;
  for (int v = 0; v < K.height; ++v) {
    for (int u = 0; u < K.width; ++u) {
      const size_t i = range.index(u, v);
      if (r.left_truth.labels.true_class[i] != sim::TrueClass::kGround) continue;
      const double z = r.left_truth.depth_m.data[i];
      const double true_range = z * Eigen::Vector3d((u - K.cx_px) / K.fx_px, (v - K.cy_px) / K.fy_px, 1).norm();
      if (true_range < 2.0 || true_range > 6.0) continue;
      ++f.band_pixels;
      if (range.state[i] == perception::RangeState::kNone) continue;
      errors.push_back(std::abs(range.range_m[i] - true_range) / true_range);
    }
  }
  f.valid_fraction = f.band_pixels > 0 ? static_cast<double>(errors.size()) / f.band_pixels : 0;
  if (!errors.empty()) {
    std::nth_element(errors.begin(), errors.begin() + errors.size() / 2, errors.end());
    f.median_error = errors[errors.size() / 2];
  }
  std::printf("[ figures  ] %s, %s stereo, pair %d: %d ground px in 2-6 m, %.1f %% with disparity, median range error %.2f %%\n",
              material.c_str(), mode == perception::StereoMode::kSgbm ? "SGBM" : "ideal", pair, f.band_pixels,
              100 * f.valid_fraction, 100 * f.median_error);
  return f;
}

void ExpectGoodStereo(const std::string& material) {
  const StereoFigures f = Measure(material, perception::StereoMode::kSgbm);
  EXPECT_GT(f.band_pixels, 5000);
  EXPECT_GE(f.valid_fraction, 0.80) << material;
  EXPECT_LT(f.median_error, 0.05) << material;
}

TEST(StereoOnRenderedTest, DirtGround) { ExpectGoodStereo("dirt"); }
TEST(StereoOnRenderedTest, FieldGrassGround) { ExpectGoodStereo("field_grass"); }
TEST(StereoOnRenderedTest, MownGrassGround) { ExpectGoodStereo("mown_grass"); }

TEST(StereoOnRenderedTest, IdealModeIsExact) {
  const StereoFigures f = Measure("dirt", perception::StereoMode::kIdeal, 1);
  EXPECT_DOUBLE_EQ(f.valid_fraction, 1.0);
  EXPECT_LT(f.median_error, 1e-5);
}

}  // namespace
}  // namespace lagr
