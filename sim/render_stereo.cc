#include "sim/render_stereo.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <random>

namespace lagr::sim {

namespace {

// 4096 standard-normal quantiles at (k + 0.5) / 4096: drawing a uniform index
// gives a Gaussian sample (tails cut at 3.5 sigma) five times faster than
// std::normal_distribution, and just as reproducible.
const std::array<float, 4096>& NormalTable() {
  static const std::array<float, 4096> table = [] {
    std::array<float, 4096> t{};
    for (int k = 0; k < 4096; ++k) {
      // Invert the CDF by bisection on erfc: exact enough and dependency-free.
      const double p = (k + 0.5) / 4096.0;
      double lo = -8, hi = 8;
      for (int it = 0; it < 60; ++it) {
        const double mid = 0.5 * (lo + hi);
        (0.5 * std::erfc(-mid / std::sqrt(2.0)) < p ? lo : hi) = mid;
      }
      t[k] = static_cast<float>(0.5 * (lo + hi));
    }
    return t;
  }();
  return table;
}

}  // namespace

void ApplyCameraNoise(ImageRgb8& image, const CameraNoise& noise, uint64_t seed) {
  if (noise.pixel_sigma <= 0 && noise.exposure_gain == 1.0) return;
  std::mt19937_64 rng(seed);
  const std::array<float, 4096>& normal = NormalTable();
  const float sigma = static_cast<float>(noise.pixel_sigma);
  const float gain = static_cast<float>(noise.exposure_gain);
  uint64_t bits = 0;
  int left = 0;
  for (uint8_t& p : image.data) {
    float v = gain * static_cast<float>(p);
    if (sigma > 0) {
      if (left == 0) {
        bits = rng();
        left = 5;  // five 12-bit indices per 64-bit draw
      }
      v += sigma * normal[bits & 4095u];
      bits >>= 12;
      --left;
    }
    p = static_cast<uint8_t>(std::clamp(std::lround(v), 0L, 255L));
  }
}

Eigen::Isometry3d StandingPose(const Heightfield& heightfield, double x_m, double y_m, double yaw_rad) {
  const Eigen::Vector3d n = heightfield.NormalAt(x_m, y_m);
  const Eigen::Vector3d heading(std::cos(yaw_rad), std::sin(yaw_rad), 0.0);
  const Eigen::Vector3d x = (heading - heading.dot(n) * n).normalized();
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear().col(0) = x;
  X.linear().col(1) = n.cross(x);
  X.linear().col(2) = n;
  X.translation() = Eigen::Vector3d(x_m, y_m, heightfield.HeightAt(x_m, y_m));
  return X;
}

StereoEyePoses EyePoses(const Eigen::Isometry3d& X_WV, const StereoPairModel& model) {
  StereoEyePoses eyes;
  eyes.X_WL = X_WV * model.X_VC;
  eyes.X_WR = eyes.X_WL;
  eyes.X_WR.translation() += eyes.X_WL.linear() * Eigen::Vector3d(model.baseline_m, 0, 0);
  return eyes;
}

StereoRenderResult RenderStereoFrame(Renderer& renderer, const Eigen::Isometry3d& X_WV, const StereoPairModel& model,
                                     int pair_index, double t_s, const CameraNoise& noise, uint64_t noise_seed,
                                     bool with_ideal_depth) {
  const StereoEyePoses eyes = EyePoses(X_WV, model);
  const Eigen::Vector3d midpoint = eyes.midpoint_W();
  StereoRenderResult out;
  out.left_truth = renderer.Render(eyes.X_WL, model.intrinsics, midpoint);
  out.right_truth = renderer.Render(eyes.X_WR, model.intrinsics, midpoint);
  StereoFrame& f = out.frame;
  f.t_s = t_s;
  f.pair_index = pair_index;
  f.model = model;
  f.left = out.left_truth.rgb;
  f.right = out.right_truth.rgb;
  // Two independent noise streams from one seed.
  std::seed_seq seq{static_cast<uint32_t>(noise_seed), static_cast<uint32_t>(noise_seed >> 32)};
  std::mt19937_64 split(seq);
  ApplyCameraNoise(f.left, noise, split());
  ApplyCameraNoise(f.right, noise, split());
  if (with_ideal_depth) f.ideal_depth_m = out.left_truth.depth_m;
  return out;
}

}  // namespace lagr::sim
