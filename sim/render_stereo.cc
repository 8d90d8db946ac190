#include "sim/render_stereo.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace lagr::sim {

void ApplyCameraNoise(ImageRgb8& image, const CameraNoise& noise, uint64_t seed) {
  if (noise.pixel_sigma <= 0 && noise.exposure_gain == 1.0) return;
  std::mt19937_64 rng(seed);
  std::normal_distribution<float> gauss(0.0f, static_cast<float>(noise.pixel_sigma));
  const float gain = static_cast<float>(noise.exposure_gain);
  const bool noisy = noise.pixel_sigma > 0;
  for (uint8_t& p : image.data) {
    float v = gain * static_cast<float>(p);
    if (noisy) v += gauss(rng);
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

StereoRenderResult RenderStereoFrame(Renderer& renderer, const Eigen::Isometry3d& X_WV, const StereoPairModel& model,
                                     int pair_index, double t_s, const CameraNoise& noise, uint64_t noise_seed,
                                     bool with_ideal_depth) {
  const Eigen::Isometry3d X_WL = X_WV * model.X_VC;
  Eigen::Isometry3d X_WR = X_WL;
  X_WR.translation() += X_WL.linear() * Eigen::Vector3d(model.baseline_m, 0, 0);
  const Eigen::Vector3d midpoint = 0.5 * (X_WL.translation() + X_WR.translation());
  StereoRenderResult out;
  out.left_truth = renderer.Render(X_WL, model.intrinsics, midpoint);
  out.right_truth = renderer.Render(X_WR, model.intrinsics, midpoint);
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
