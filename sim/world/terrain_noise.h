// TerrainNoise: seeded fractal gradient (Perlin) noise for procedural terrain.
//
// Each octave k samples 2-D gradient noise at frequency 2^k / wavelength_m with
// amplitude amplitude_m * persistence^k and its own seeded permutation table
// and offset, so octaves do not line up at the origin. The permutation tables
// come from std::mt19937_64 with an explicit Fisher-Yates shuffle (not
// std::shuffle, whose use of the engine is implementation-defined), so the same
// seed gives bit-identical heights on every platform with IEEE doubles.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "sim/world/world.h"

namespace lagr::sim {

class TerrainNoise {
 public:
  TerrainNoise(const NoiseSpec& spec, uint64_t seed);

  // Height in metres at (x, y): the sum of the octaves. Each octave's gradient
  // noise lies in [-1, 1], so |height| <= amplitude_m * sum(persistence^k).
  double HeightAt(double x_m, double y_m) const;

  // Single-octave gradient noise in [-1, 1] with unit wavelength (for tests).
  double GradientNoise(int octave, double x, double y) const;

 private:
  struct Octave {
    std::array<uint8_t, 512> perm;  // permutation repeated twice: no wrap-around masks
    double offset_x = 0.0;
    double offset_y = 0.0;
  };

  const NoiseSpec spec_;
  std::vector<Octave> octaves_;
};

}  // namespace lagr::sim
