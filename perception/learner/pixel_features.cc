#include "perception/learner/pixel_features.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace lagr::perception {
namespace {

// RatioToByte for every (a, b), then binned: 64 KiB, built once.
struct RatioBinTable {
  std::array<uint8_t, 256 * 256> bin{};
  RatioBinTable() {
    for (int a = 0; a < 256; ++a)
      for (int b = 0; b < 256; ++b)
        bin[a * 256 + b] = ByteToBin(RatioToByte(static_cast<uint8_t>(a), static_cast<uint8_t>(b)));
  }
};

const RatioBinTable& RatioBins() {
  static const RatioBinTable table;
  return table;
}

}  // namespace

uint8_t RatioToByte(uint8_t a, uint8_t b) {
  const double v = 128.0 + 64.0 * std::log2((a + 1.0) / (b + 1.0));
  return static_cast<uint8_t>(std::clamp(std::floor(v), 0.0, 255.0));
}

namespace {

// The LBP code of the centre c given its neighbours in Fig. 3c order, and the
// raw contrast (mean above minus mean not above; an empty side takes c).
// Branch-free: this runs once per pixel.
inline int Lbp(const std::array<int, 8>& nb, int c, float* contrast) {
  static constexpr std::array<float, 9> kInv = {0.0f, 1.0f, 1.0f / 2, 1.0f / 3, 1.0f / 4,
                                                1.0f / 5, 1.0f / 6, 1.0f / 7, 1.0f / 8};
  int code = 0, above_sum = 0, above_n = 0, total = 0;
  for (int k = 0; k < 8; ++k) {
    const int gt = nb[k] > c;
    code |= gt << k;
    above_sum += gt * nb[k];
    above_n += gt;
    total += nb[k];
  }
  const int below_n = 8 - above_n;
  const float above = above_n ? static_cast<float>(above_sum) * kInv[above_n] : static_cast<float>(c);
  const float below = below_n ? static_cast<float>(total - above_sum) * kInv[below_n] : static_cast<float>(c);
  *contrast = above - below;
  return code;
}

}  // namespace

LbpResult ComputeLbp(const std::array<uint8_t, 9>& w) {
  float contrast = 0.0f;
  const int code = Lbp({w[0], w[1], w[2], w[3], w[5], w[6], w[7], w[8]}, w[4], &contrast);
  return {code, contrast};
}

void FeatureImage::Compute(const ImageRgb8& image, TextureFeature texture) {
  if (image.data.size() != static_cast<std::size_t>(image.width) * image.height * 3)
    throw std::invalid_argument("FeatureImage::Compute: image data size does not match width x height x 3");
  width_ = image.width;
  height_ = image.height;
  const std::size_t n = static_cast<std::size_t>(width_) * height_;
  intensity_.resize(n);
  // Only the border stays invalid; every interior pixel is overwritten below.
  features_.resize(n);
  for (int u = 0; u < width_; ++u) {
    features_[u] = PixelFeature{};
    features_[n - 1 - u] = PixelFeature{};
  }
  for (int v = 0; v < height_; ++v) {
    features_[static_cast<std::size_t>(v) * width_] = PixelFeature{};
    features_[static_cast<std::size_t>(v) * width_ + width_ - 1] = PixelFeature{};
  }
  const uint8_t* px = image.data.data();
  for (std::size_t i = 0; i < n; ++i) intensity_[i] = Intensity(px[3 * i], px[3 * i + 1], px[3 * i + 2]);

  const auto& ratio = RatioBins().bin;
  const int w = width_;
  for (int v = 1; v + 1 < height_; ++v) {
    const uint8_t* up = &intensity_[static_cast<std::size_t>(v - 1) * w];
    const uint8_t* mid = up + w;
    const uint8_t* down = mid + w;
    for (int u = 1; u + 1 < w; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * w + u;
      const uint8_t r = px[3 * i], g = px[3 * i + 1], b = px[3 * i + 2];
      float contrast;
      const int lbp = Lbp({up[u - 1], up[u], up[u + 1], mid[u - 1], mid[u + 1], down[u - 1], down[u], down[u + 1]},
                          mid[u], &contrast);
      PixelFeature& f = features_[i];
      f.bin[kRg] = ratio[r * 256 + g];
      f.bin[kGb] = ratio[g * 256 + b];
      f.bin[kIntensity] = ByteToBin(mid[u]);
      f.bin[kLbp] = ByteToBin(lbp);
      f.riu2 = {kNoRiu2Code, kNoRiu2Code};
      f.contrast = contrast * (1.0f / 255.0f);
    }
  }
  if (texture == TextureFeature::kLbpRiu2Multiscale) AddRiu2();
}

void FeatureImage::AddRiu2() {
  const int w = width_, h = height_;
  constexpr int b = kRiu2Border_px;
  for (int v = 1; v + 1 < h; ++v) {
    for (int u = 1; u + 1 < w; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * w + u;
      if (v < b || v + b >= h || u < b || u + b >= w) {
        features_[i] = PixelFeature{};  // the radius-2 circle leaves the image
        continue;
      }
      features_[i].riu2 = Riu2Codes(&intensity_[i], w);
    }
  }
}

}  // namespace lagr::perception
