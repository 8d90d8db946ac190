#include "sim/world/terrain_noise.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace lagr::sim {
namespace {

double Fade(double t) { return t * t * t * (t * (t * 6.0 - 15.0) + 10.0); }
double Lerp(double a, double b, double t) { return a + t * (b - a); }

// Eight gradient directions (unit length): the dot product with an offset of
// at most (1, 1) from a corner keeps each corner term in [-sqrt(2), sqrt(2)].
double Grad(uint8_t hash, double x, double y) {
  constexpr double k = 0.70710678118654752;
  switch (hash & 7) {
    case 0: return x;
    case 1: return -x;
    case 2: return y;
    case 3: return -y;
    case 4: return k * (x + y);
    case 5: return k * (x - y);
    case 6: return k * (-x + y);
    default: return k * (-x - y);
  }
}

}  // namespace

TerrainNoise::TerrainNoise(const NoiseSpec& spec, uint64_t seed) : spec_(spec) {
  std::mt19937_64 rng(seed);
  octaves_.resize(static_cast<size_t>(std::max(spec.octaves, 0)));
  for (Octave& o : octaves_) {
    std::array<uint8_t, 256> p;
    for (int i = 0; i < 256; ++i) p[i] = static_cast<uint8_t>(i);
    for (int i = 255; i > 0; --i) {
      const int j = static_cast<int>(rng() % static_cast<uint64_t>(i + 1));
      std::swap(p[i], p[j]);
    }
    for (int i = 0; i < 512; ++i) o.perm[i] = p[i & 255];
    // Offsets in [0, 256) lattice units, from the top 53 bits.
    o.offset_x = static_cast<double>(rng() >> 11) * 0x1.0p-53 * 256.0;
    o.offset_y = static_cast<double>(rng() >> 11) * 0x1.0p-53 * 256.0;
  }
}

double TerrainNoise::GradientNoise(int octave, double x, double y) const {
  const Octave& o = octaves_[static_cast<size_t>(octave)];
  x += o.offset_x;
  y += o.offset_y;
  const double fx = std::floor(x);
  const double fy = std::floor(y);
  // Lattice coordinates wrap every 256 cells; terrains are far smaller than
  // 256 wavelengths of the finest octave in practice, and wrapping is seamless.
  const int xi = static_cast<int>(static_cast<int64_t>(fx) & 255);
  const int yi = static_cast<int>(static_cast<int64_t>(fy) & 255);
  const double dx = x - fx;
  const double dy = y - fy;
  const auto& P = o.perm;
  const uint8_t aa = P[P[xi] + yi];
  const uint8_t ab = P[P[xi] + yi + 1];
  const uint8_t ba = P[P[xi + 1] + yi];
  const uint8_t bb = P[P[xi + 1] + yi + 1];
  const double u = Fade(dx);
  const double v = Fade(dy);
  const double n = Lerp(Lerp(Grad(aa, dx, dy), Grad(ba, dx - 1.0, dy), u),
                        Lerp(Grad(ab, dx, dy - 1.0), Grad(bb, dx - 1.0, dy - 1.0), u), v);
  // 2-D Perlin noise with unit gradients is bounded by sqrt(2)/2; scale to [-1, 1].
  return std::clamp(n * 1.41421356237309505, -1.0, 1.0);
}

double TerrainNoise::HeightAt(double x_m, double y_m) const {
  if (spec_.amplitude_m == 0.0) return 0.0;
  double h = 0.0;
  double amplitude = spec_.amplitude_m;
  double frequency = 1.0 / spec_.wavelength_m;
  for (size_t k = 0; k < octaves_.size(); ++k) {
    h += amplitude * GradientNoise(static_cast<int>(k), x_m * frequency, y_m * frequency);
    amplitude *= spec_.persistence;
    frequency *= 2.0;
  }
  return h;
}

}  // namespace lagr::sim
