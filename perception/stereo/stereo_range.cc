#include "perception/stereo/stereo_range.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace lagr::perception {
namespace {

cv::Mat Grey(const ImageRgb8& img) {
  const cv::Mat rgb(img.height, img.width, CV_8UC3, const_cast<uint8_t*>(img.data.data()));
  cv::Mat grey;
  cv::cvtColor(rgb, grey, cv::COLOR_RGB2GRAY);
  return grey;
}

void CheckImage(const ImageRgb8& img, const PinholeIntrinsics& K, const char* which) {
  if (img.width != K.width || img.height != K.height || img.data.size() != static_cast<size_t>(K.width) * K.height * 3) {
    throw std::invalid_argument(fmt::format("StereoRange: {} image is {}x{} ({} bytes), the model says {}x{}", which,
                                            img.width, img.height, img.data.size(), K.width, K.height));
  }
}

}  // namespace

struct StereoRange::Matcher {
  cv::Ptr<cv::StereoSGBM> sgbm;
  int num_disparities = 0;
  cv::Mat left_padded, right_padded, disparity;
};

StereoRange::StereoRange(const StereoOptions& options) : options_(options), matcher_(std::make_unique<Matcher>()) {
  options_.Validate();
}

StereoRange::~StereoRange() = default;

RangeImage StereoRange::ComputeRange(const StereoFrame& frame, const Eigen::Isometry3d& X_WV) {
  const PinholeIntrinsics& K = frame.model.intrinsics;
  const int w = K.width, h = K.height;
  const size_t n = static_cast<size_t>(w) * h;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  disparity_px_.width = w;
  disparity_px_.height = h;
  disparity_px_.data.assign(n, nan);
  const double fb = K.fx_px * frame.model.baseline_m;

  // Depth along the optical axis per pixel (NaN = none).
  std::vector<float> depth(n, nan);
  if (options_.mode == StereoMode::kIdeal) {
    const ImageF32& ideal = frame.ideal_depth_m;
    if (ideal.width != w || ideal.height != h || ideal.data.size() != n) {
      throw std::invalid_argument("StereoRange: `stereo: ideal` needs StereoFrame::ideal_depth_m of the image's size");
    }
    for (size_t i = 0; i < n; ++i) {
      const float z = ideal.data[i];
      if (std::isfinite(z) && z > 0) {
        depth[i] = z;
        disparity_px_.data[i] = static_cast<float>(fb / z);
      }
    }
  } else {
    CheckImage(frame.left, K, "left");
    CheckImage(frame.right, K, "right");
    Matcher& m = *matcher_;
    const int nd = options_.NumDisparitiesFor(K.fx_px, frame.model.baseline_m);
    if (!m.sgbm || m.num_disparities != nd) {
      const int bs = options_.block_size;
      m.sgbm = cv::StereoSGBM::create(0, nd, bs, 8 * bs * bs, 32 * bs * bs, options_.disp12_max_diff,
                                      options_.pre_filter_cap, options_.uniqueness_ratio, options_.speckle_window,
                                      options_.speckle_range, cv::StereoSGBM::MODE_SGBM_3WAY);
      m.num_disparities = nd;
    }
    cv::copyMakeBorder(Grey(frame.left), m.left_padded, 0, 0, nd, 0, cv::BORDER_REPLICATE);
    cv::copyMakeBorder(Grey(frame.right), m.right_padded, 0, 0, nd, 0, cv::BORDER_REPLICATE);
    m.sgbm->compute(m.left_padded, m.right_padded, m.disparity);
    for (int v = 0; v < h; ++v) {
      const int16_t* row = m.disparity.ptr<int16_t>(v) + nd;
      for (int u = 0; u < w; ++u) {
        const int16_t d16 = row[u];
        // A match inside the padding is not a real match.
        if (d16 <= 0 || d16 > 16 * u + 8) continue;
        const double d = d16 / 16.0;
        const size_t i = static_cast<size_t>(v) * w + u;
        disparity_px_.data[i] = static_cast<float>(d);
        depth[i] = static_cast<float>(fb / d);
      }
    }
  }

  RangeImage out;
  out.t_s = frame.t_s;
  out.pair_index = frame.pair_index;
  out.width = w;
  out.height = h;
  out.X_WV = X_WV;
  out.X_VC = frame.model.X_VC;
  const Eigen::Vector3f nan3 = Eigen::Vector3f::Constant(nan);
  out.points_V.assign(n, nan3);
  out.points_W.assign(n, nan3);
  out.state.assign(n, RangeState::kNone);
  out.range_m.assign(n, nan);
  const Eigen::Isometry3d X_WC = X_WV * frame.model.X_VC;
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const size_t i = static_cast<size_t>(v) * w + u;
      const double z = depth[i];
      if (!std::isfinite(z)) continue;
      const Eigen::Vector3d p_C((u - K.cx_px) * z / K.fx_px, (v - K.cy_px) * z / K.fy_px, z);
      out.points_V[i] = (frame.model.X_VC * p_C).cast<float>();
      out.points_W[i] = (X_WC * p_C).cast<float>();
      const double r = p_C.norm();
      out.range_m[i] = static_cast<float>(r);
      out.state[i] = r <= options_.reliable_range_m ? RangeState::kNear : RangeState::kFar;
    }
  }
  return out;
}

}  // namespace lagr::perception
