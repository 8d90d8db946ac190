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
//   riu2         with `texture: lbp_riu2_multiscale` only: the uniform
//                rotation-invariant LBP codes (0..9) at radii 1 and 2 px of the
//                intensity image (lbp_riu2.h), each its own bin.
// Each 0..255 value goes to one of 8 bins of width 32 (bin = value >> 5). The
// one-pixel image border has no 3x3 neighbourhood and carries no features; with
// the riu2 texture, neither does the 2-pixel border (the radius-2 circle).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "perception/learner/lbp_riu2.h"
#include "perception/learner/perception_options.h"
#include "vehicle/interface/sensor_msgs.h"

namespace lagr::perception {

enum Histogram : int { kRg = 0, kGb = 1, kIntensity = 2, kLbp = 3, kNumHistograms = 4 };
inline constexpr int kNumBins = 8;

inline constexpr uint8_t kNoRiu2Code = 0xFF;

// One pixel's features: the four bin indices, the riu2 codes (kNoRiu2Code
// unless the texture is riu2) and the contrast (0..1); contrast < 0 marks a
// pixel without features (the border).
struct PixelFeature {
  std::array<uint8_t, kNumHistograms> bin{};
  std::array<uint8_t, kRiu2Radii> riu2{kNoRiu2Code, kNoRiu2Code};
  float contrast = -1.0f;
  bool valid() const { return contrast >= 0.0f; }
  bool has_riu2() const { return riu2[0] != kNoRiu2Code; }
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
  void Compute(const ImageRgb8& image, TextureFeature texture = TextureFeature::kLbp);

  int width() const { return width_; }
  int height() const { return height_; }
  const PixelFeature& at(int u, int v) const { return features_[static_cast<std::size_t>(v) * width_ + u]; }
  const std::vector<PixelFeature>& features() const { return features_; }

 private:
  // The riu2 codes of every pixel kRiu2Border_px inside; the ring between
  // loses its features.
  void AddRiu2();

  int width_ = 0;
  int height_ = 0;
  std::vector<uint8_t> intensity_;
  std::vector<PixelFeature> features_;
};

}  // namespace lagr::perception
