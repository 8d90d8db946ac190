#include "perception/learner/lbp_riu2.h"

#include <bit>
#include <cmath>

namespace lagr::perception {
namespace {

constexpr int kAxisScale = 64;                       // each axis weight in 1/64
constexpr int kScale = kAxisScale * kAxisScale;      // a sample's weights sum to this

struct Tap {
  std::ptrdiff_t du = 0, dv = 0;
  int weight = 0;
};

// One circle: its 8 samples, each 1 tap (on an axis) or 4 (diagonal).
struct Circle {
  std::array<std::array<Tap, 4>, kRiu2Samples> taps{};
  std::array<int, kRiu2Samples> count{};
};

Circle MakeCircle(int radius_px) {
  Circle c;
  // Diagonal samples sit at d = R / sqrt(2) on both axes: between pixels i0
  // and i0 + 1, the nearer taking the larger weight.
  const double d = radius_px / std::sqrt(2.0);
  const int i0 = static_cast<int>(std::floor(d));
  const int far = static_cast<int>(std::lround((d - i0) * kAxisScale));
  const int near = kAxisScale - far;
  // Unit directions of p = 0..7 (u right, v down, counter-clockwise on screen).
  static constexpr int kDu[kRiu2Samples] = {1, 1, 0, -1, -1, -1, 0, 1};
  static constexpr int kDv[kRiu2Samples] = {0, -1, -1, -1, 0, 1, 1, 1};
  for (int p = 0; p < kRiu2Samples; ++p) {
    if (kDu[p] == 0 || kDv[p] == 0) {
      c.taps[p][0] = {kDu[p] * radius_px, kDv[p] * radius_px, kScale};
      c.count[p] = 1;
      continue;
    }
    const int ax[2] = {i0, i0 + 1};
    const int w[2] = {near, far};
    int k = 0;
    for (int a = 0; a < 2; ++a)
      for (int b = 0; b < 2; ++b) c.taps[p][k++] = {kDu[p] * ax[a], kDv[p] * ax[b], w[a] * w[b]};
    c.count[p] = 4;
  }
  return c;
}

struct Tables {
  std::array<Circle, kRiu2Radii> circles;
  std::array<uint8_t, 256> code{};
  Tables() {
    for (int r = 0; r < kRiu2Radii; ++r) circles[r] = MakeCircle(kRiu2Radius_px[r]);
    for (int s = 0; s < 256; ++s) {
      const auto signs = static_cast<uint8_t>(s);
      // Changes between neighbours around the circle: bit p against bit p - 1.
      const auto rotated = static_cast<uint8_t>((signs << 1) | (signs >> 7));
      const int changes = std::popcount(static_cast<unsigned>(signs ^ rotated));
      code[s] = static_cast<uint8_t>(changes <= 2 ? std::popcount(static_cast<unsigned>(signs)) : kRiu2NonUniform);
    }
  }
};

const Tables& Riu2Tables() {
  static const Tables tables;
  return tables;
}

}  // namespace

uint8_t Riu2CodeOfSigns(uint8_t signs) { return Riu2Tables().code[signs]; }

uint8_t Riu2Signs(const uint8_t* centre, std::ptrdiff_t stride, int radius_index) {
  const Circle& c = Riu2Tables().circles[radius_index];
  const int threshold = kScale * centre[0];
  unsigned signs = 0;
  for (int p = 0; p < kRiu2Samples; ++p) {
    int g = 0;
    for (int k = 0; k < c.count[p]; ++k) {
      const Tap& t = c.taps[p][k];
      g += t.weight * centre[t.dv * stride + t.du];
    }
    signs |= static_cast<unsigned>(g >= threshold) << p;
  }
  return static_cast<uint8_t>(signs);
}

std::array<uint8_t, kRiu2Radii> Riu2Codes(const uint8_t* centre, std::ptrdiff_t stride) {
  const auto& code = Riu2Tables().code;
  std::array<uint8_t, kRiu2Radii> out{};
  for (int r = 0; r < kRiu2Radii; ++r) out[r] = code[Riu2Signs(centre, stride, r)];
  return out;
}

}  // namespace lagr::perception
