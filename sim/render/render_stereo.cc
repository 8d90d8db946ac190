#include "sim/render/render_stereo.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <vector>

#include "sim/render/auto_exposure.h"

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
  // gain * p and sigma * z tabulated once per image: the same float products
  // as per pixel, so the same bytes, at a fraction of the work.
  const float sigma = static_cast<float>(noise.pixel_sigma);
  const float gain = static_cast<float>(noise.exposure_gain);
  std::array<float, 256> scaled;
  for (int i = 0; i < 256; ++i) scaled[i] = gain * static_cast<float>(i);
  // std::lround(v) clamped to [0, 255], without the libm call: v + 0.5 is
  // exact in double, and truncating it equals rounding half away from zero
  // wherever the result is not clamped.
  const auto to_byte = [](float v) {
    const double r = static_cast<double>(v) + 0.5;
    return r <= 0.0 ? uint8_t{0} : r >= 255.0 ? uint8_t{255} : static_cast<uint8_t>(static_cast<int>(r));
  };
  std::vector<uint8_t>& data = image.data;
  if (sigma <= 0) {
    for (uint8_t& p : data) p = to_byte(scaled[p]);
    return;
  }
  const std::array<float, 4096>& normal = NormalTable();
  std::array<float, 4096> offsets;
  for (std::size_t k = 0; k < offsets.size(); ++k) offsets[k] = sigma * normal[k];
  std::mt19937_64 rng(seed);
  // Five 12-bit indices per 64-bit draw, low bits first.
  for (std::size_t i = 0; i < data.size(); i += 5) {
    uint64_t bits = rng();
    const std::size_t end = std::min(data.size(), i + 5);
    for (std::size_t j = i; j < end; ++j, bits >>= 12) data[j] = to_byte(scaled[data[j]] + offsets[bits & 4095u]);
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

std::array<EyeRequest, 2> StereoEyeRequests(const Eigen::Isometry3d& X_WV, const StereoPairModel& model,
                                            uint64_t noise_seed, bool with_truth, bool with_ideal_depth,
                                            const std::optional<ShadowCaster>& caster) {
  const StereoEyePoses eyes = EyePoses(X_WV, model);
  // Two independent noise streams from one seed.
  std::seed_seq seq{static_cast<uint32_t>(noise_seed), static_cast<uint32_t>(noise_seed >> 32)};
  std::mt19937_64 split(seq);
  std::array<EyeRequest, 2> requests;
  requests[0].X_WC = eyes.X_WL;
  requests[1].X_WC = eyes.X_WR;
  for (EyeRequest& r : requests) {
    r.K = model.intrinsics;
    r.lod_origin_W = eyes.midpoint_W();
    r.outputs = {.depth = with_truth, .labels = with_truth};
    r.noise_seed = split();
    r.caster = caster;
  }
  requests[0].outputs.depth = with_truth || with_ideal_depth;
  return requests;
}

EyeResult RenderEye(Renderer& renderer, const EyeRequest& request, const CameraNoise& noise, bool keep_clean_rgb) {
  return ExposeEye(renderer.Render(request.X_WC, request.K, request.lod_origin_W, request.outputs, request.caster),
                   request, noise, keep_clean_rgb);
}

EyeResult ExposeEye(RenderedView clean, const EyeRequest& request, const CameraNoise& noise, bool keep_clean_rgb) {
  EyeResult out;
  out.truth = std::move(clean);
  out.metered_grey = MeterGrey(out.truth.rgb);
  if (keep_clean_rgb) {
    out.image = out.truth.rgb;
  } else {
    out.image = std::move(out.truth.rgb);
    out.truth.rgb = {};
  }
  ApplyCameraNoise(out.image, noise, request.noise_seed);
  return out;
}

StereoRenderResult AssembleStereoFrame(const StereoPairModel& model, int pair_index, double t_s, EyeResult left,
                                       EyeResult right, bool with_ideal_depth) {
  StereoRenderResult out;
  StereoFrame& f = out.frame;
  f.t_s = t_s;
  f.pair_index = pair_index;
  f.model = model;
  f.left = std::move(left.image);
  f.right = std::move(right.image);
  if (with_ideal_depth) f.ideal_depth_m = left.truth.depth_m;
  out.metered_grey = 0.5 * (left.metered_grey + right.metered_grey);
  out.left_truth = std::move(left.truth);
  out.right_truth = std::move(right.truth);
  return out;
}

StereoRenderResult RenderStereoFrame(Renderer& renderer, const Eigen::Isometry3d& X_WV, const StereoPairModel& model,
                                     int pair_index, double t_s, const CameraNoise& noise, uint64_t noise_seed,
                                     bool with_ideal_depth, const std::optional<ShadowCaster>& caster) {
  const std::array<EyeRequest, 2> eyes = StereoEyeRequests(X_WV, model, noise_seed, true, with_ideal_depth, caster);
  EyeResult left = RenderEye(renderer, eyes[0], noise, true);
  EyeResult right = RenderEye(renderer, eyes[1], noise, true);
  return AssembleStereoFrame(model, pair_index, t_s, std::move(left), std::move(right), with_ideal_depth);
}

}  // namespace lagr::sim
