#include "perception/pixel_features.h"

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

LbpResult ComputeLbp(const std::array<uint8_t, 9>& w) {
  // Neighbour order and weights of Fig. 3c: row by row, skipping the centre.
  static constexpr std::array<int, 8> kIndex = {0, 1, 2, 3, 5, 6, 7, 8};
  const int c = w[4];
  int code = 0, above_sum = 0, above_n = 0, below_sum = 0, below_n = 0;
  for (int k = 0; k < 8; ++k) {
    const int v = w[kIndex[k]];
    if (v > c) {
      code |= 1 << k;
      above_sum += v;
      ++above_n;
    } else {
      below_sum += v;
      ++below_n;
    }
  }
  const double above = above_n ? static_cast<double>(above_sum) / above_n : c;
  const double below = below_n ? static_cast<double>(below_sum) / below_n : c;
  return {code, above - below};
}

void FeatureImage::Compute(const ImageRgb8& image) {
  if (image.data.size() != static_cast<std::size_t>(image.width) * image.height * 3)
    throw std::invalid_argument("FeatureImage::Compute: image data size does not match width x height x 3");
  width_ = image.width;
  height_ = image.height;
  const std::size_t n = static_cast<std::size_t>(width_) * height_;
  intensity_.resize(n);
  features_.assign(n, PixelFeature{});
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
      const LbpResult t = ComputeLbp({up[u - 1], up[u], up[u + 1], mid[u - 1], mid[u], mid[u + 1],
                                      down[u - 1], down[u], down[u + 1]});
      PixelFeature& f = features_[i];
      f.bin[kRg] = ratio[r * 256 + g];
      f.bin[kGb] = ratio[g * 256 + b];
      f.bin[kIntensity] = ByteToBin(mid[u]);
      f.bin[kLbp] = ByteToBin(t.lbp);
      f.contrast = static_cast<float>(t.contrast / 255.0);
    }
  }
}

}  // namespace lagr::perception
