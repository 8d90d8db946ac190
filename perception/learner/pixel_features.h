// Per-pixel colour and texture features of §3.1 step 2, computed once per
// image and shared by model building (cells) and classification (windows).
//
// For every pixel:
//   R/G and G/B  each mapped onto 0..255 by byte = clamp(128 + 64 log2(ratio)),
//                ratio = (R + 1) / (G + 1) (resp. (G + 1) / (B + 1)): equal
//                channels give 128, each halving or doubling moves 64, and the
//                +1 keeps black pixels finite. Monotone, symmetric in the two
//                channels, and bounded, as the paper's 0..255 histograms need.
//   intensity    0.299 R + 0.587 G + 0.114 B (integer, floor), already 0..255.
//   LBP          the 3x3 Local Binary Pattern of the intensity image (Fig. 3):
//                neighbours strictly larger than the centre are 1, weighted by
//                2^0..2^7 row by row (top-left 2^0, top-right 2^2, left 2^3,
//                right 2^4, bottom-left 2^5, bottom-right 2^7).
//   contrast     mean of the window values above the centre minus the mean of
//                those not above (Fig. 3: 13.25); a side with no values takes
//                the centre value. Scaled to 0..1 by dividing by 255.
// Each 0..255 value goes to one of 8 bins of width 32 (bin = value >> 5). The
// one-pixel image border has no 3x3 neighbourhood and carries no features.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "vehicle/interface/sensor_msgs.h"

namespace lagr::perception {

enum Histogram : int { kRg = 0, kGb = 1, kIntensity = 2, kLbp = 3, kNumHistograms = 4 };
inline constexpr int kNumBins = 8;

// One pixel's features: the four bin indices and the contrast (0..1);
// contrast < 0 marks a pixel without features (the border).
struct PixelFeature {
  std::array<uint8_t, kNumHistograms> bin{};
  float contrast = -1.0f;
  bool valid() const { return contrast >= 0.0f; }
};

struct LbpResult {
  int lbp = 0;              // 0..255
  double contrast = 0.0;    // before scaling, in intensity units
};

// The LBP code and contrast of a 3x3 neighbourhood given row by row.
LbpResult ComputeLbp(const std::array<uint8_t, 9>& window);

// The documented ratio mapping: a / b onto 0..255 (see the file comment).
uint8_t RatioToByte(uint8_t a, uint8_t b);
// Integer intensity 0.299 R + 0.587 G + 0.114 B, floored.
inline uint8_t Intensity(uint8_t r, uint8_t g, uint8_t b) {
  return static_cast<uint8_t>((299u * r + 587u * g + 114u * b) / 1000u);
}
inline uint8_t ByteToBin(int value) { return static_cast<uint8_t>(value >> 5); }

class FeatureImage {
 public:
  // Recomputes every pixel's features; reuses its buffers across frames.
  void Compute(const ImageRgb8& image);

  int width() const { return width_; }
  int height() const { return height_; }
  const PixelFeature& at(int u, int v) const { return features_[static_cast<std::size_t>(v) * width_ + u]; }
  const std::vector<PixelFeature>& features() const { return features_; }

 private:
  int width_ = 0;
  int height_ = 0;
  std::vector<uint8_t> intensity_;
  std::vector<PixelFeature> features_;
};

}  // namespace lagr::perception
