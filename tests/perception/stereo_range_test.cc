#include "perception/stereo/stereo_range.h"

#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "tools/common/config_error.h"
#include "tools/common/yaml_map.h"

namespace lagr::perception {
namespace {

// A rectified pair looking at a fronto-parallel textured plane at depth z_m:
// the right image is the left shifted by d = fx * b / z pixels (integer d here).
StereoFrame PlanePair(double z_m, int width = 320, int height = 240) {
  StereoFrame f;
  f.model.intrinsics = {width, height, 250.0, 250.0, 0.5 * (width - 1), 0.5 * (height - 1)};
  f.model.baseline_m = 0.12;
  const int d = static_cast<int>(std::lround(250.0 * 0.12 / z_m));
  std::mt19937_64 rng(3);
  std::uniform_int_distribution<int> grey(20, 235);
  // Texture on a 2-px grid so it survives SGBM's smoothing.
  std::vector<uint8_t> scene(static_cast<size_t>(width + d) * height);
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width + d; u += 2) {
      const uint8_t g = static_cast<uint8_t>(grey(rng));
      scene[v * (width + d) + u] = g;
      if (u + 1 < width + d) scene[v * (width + d) + u + 1] = g;
    }
  }
  auto image = [&](int shift) {
    ImageRgb8 img{width, height, std::vector<uint8_t>(static_cast<size_t>(width) * height * 3)};
    for (int v = 0; v < height; ++v) {
      for (int u = 0; u < width; ++u) {
        for (int c = 0; c < 3; ++c) img.data[(v * width + u) * 3 + c] = scene[v * (width + d) + u + shift];
      }
    }
    return img;
  };
  f.left = image(0);   // left pixel u sees scene column u ...
  f.right = image(d);  // ... which the right camera sees at u - d: disparity d
  return f;
}

TEST(StereoRangeTest, PlaneAtKnownDepth) {
  const double z = 3.0;  // d = 10 px
  StereoRange stereo;
  const StereoFrame f = PlanePair(z);
  const RangeImage r = stereo.ComputeRange(f, Eigen::Isometry3d::Identity());
  std::vector<double> errors;
  for (size_t i = 0; i < r.state.size(); ++i) {
    if (r.state[i] == RangeState::kNone) continue;
    errors.push_back(std::abs(0.12 * 250.0 / stereo.last_disparity_px().data[i] - z));
  }
  const double fraction = static_cast<double>(errors.size()) / r.state.size();
  std::sort(errors.begin(), errors.end());
  ASSERT_FALSE(errors.empty());
  const double median = errors[errors.size() / 2], p99 = errors[errors.size() * 99 / 100];
  EXPECT_GT(fraction, 0.9) << "valid fraction " << fraction;
  EXPECT_LT(median, 0.01 * z) << "median depth error " << median;
  EXPECT_LT(p99, 0.03 * z) << "99th percentile depth error " << p99;
  // The centre pixel's point: straight ahead of the camera.
  const size_t c = r.index(160, 120);
  ASSERT_EQ(r.state[c], RangeState::kNear);
  EXPECT_NEAR(r.points_V[c].z(), z, 0.03);
  EXPECT_NEAR(r.range_m[c], z, 0.03);
}

TEST(StereoRangeTest, LeftEdgeGetsDisparityThanksToPadding) {
  StereoRange stereo;
  const RangeImage r = stereo.ComputeRange(PlanePair(3.0), Eigen::Isometry3d::Identity());
  int valid = 0;
  for (int v = 20; v < 220; ++v) {
    for (int u = 12; u < 40; ++u) valid += r.state[r.index(u, v)] != RangeState::kNone;
  }
  EXPECT_GT(valid, 0.8 * 200 * 28) << valid;
}

TEST(StereoRangeTest, BeyondReliableRangeIsFar) {
  StereoOptions o;
  o.reliable_range_m = 2.0;
  StereoRange stereo(o);
  const RangeImage r = stereo.ComputeRange(PlanePair(3.0), Eigen::Isometry3d::Identity());
  const size_t c = r.index(160, 120);
  EXPECT_EQ(r.state[c], RangeState::kFar);
  EXPECT_NEAR(r.range_m[c], 3.0, 0.05);
}

TEST(StereoRangeTest, IdealModeUsesRenderedDepthAndPose) {
  StereoOptions o;
  o.mode = StereoMode::kIdeal;
  StereoRange stereo(o);
  StereoFrame f = PlanePair(3.0);
  f.ideal_depth_m = {320, 240, std::vector<float>(320 * 240, 8.0f)};
  f.ideal_depth_m.data[0] = std::numeric_limits<float>::infinity();  // sky
  // Camera looking along V +x at 1 m height; vehicle at (10, 5), yawed 90 deg.
  Eigen::Matrix3d R_VC;
  R_VC << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  f.model.X_VC.linear() = R_VC;
  f.model.X_VC.translation() = Eigen::Vector3d(0, 0, 1);
  Eigen::Isometry3d X_WV = Eigen::Isometry3d::Identity();
  X_WV.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X_WV.translation() = Eigen::Vector3d(10, 5, 0);
  const RangeImage r = stereo.ComputeRange(f, X_WV);
  EXPECT_EQ(r.state[0], RangeState::kNone);
  const size_t c = r.index(160, 120);
  EXPECT_EQ(r.state[c], RangeState::kFar);  // 8 m > 6.5 m
  EXPECT_NEAR(r.points_V[c].x(), 8.0, 1e-3);
  EXPECT_NEAR(r.points_V[c].z(), 1.0 - 0.5 * 8.0 / 250.0, 1e-3);
  EXPECT_NEAR(r.points_W[c].x(), 10.0 - r.points_V[c].y(), 1e-3);
  EXPECT_NEAR(r.points_W[c].y(), 5.0 + 8.0, 1e-3);
}

TEST(StereoRangeTest, IdealModeWithoutDepthThrows) {
  StereoOptions o;
  o.mode = StereoMode::kIdeal;
  StereoRange stereo(o);
  EXPECT_THROW(stereo.ComputeRange(PlanePair(3.0), Eigen::Isometry3d::Identity()), std::invalid_argument);
}

TEST(StereoOptionsTest, DecodesModeAndOptions) {
  YamlMap m = YamlMap::LoadString("stereo: ideal\nstereo_options: {reliable_range_m: 5.0, num_disparities: 32}\n", "t.yaml");
  const StereoOptions o = StereoOptions::FromYaml(m);
  EXPECT_EQ(o.mode, StereoMode::kIdeal);
  EXPECT_DOUBLE_EQ(o.reliable_range_m, 5.0);
  EXPECT_EQ(o.NumDisparitiesFor(250, 0.12), 32);
  EXPECT_EQ(StereoOptions().NumDisparitiesFor(251.1, 0.12), 48);  // 30.1 px / 0.7 m = 43 -> 48
}

TEST(StereoOptionsTest, BadValuesNameFileLineAndKey) {
  YamlMap m = YamlMap::LoadString("stereo: sgbm\nstereo_options:\n  block_size: 4\n", "t.yaml");
  try {
    StereoOptions::FromYaml(m);
    FAIL() << "no throw";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("t.yaml:3:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("stereo_options.block_size"), std::string::npos) << e.what();
  }
  YamlMap bad = YamlMap::LoadString("stereo: laser\n", "t.yaml");
  EXPECT_THROW(StereoOptions::FromYaml(bad), ConfigError);
}

}  // namespace
}  // namespace lagr::perception
