// GeneratorRandom: numbers for a world generator from a seeded Mersenne
// Twister (tools/common/seed_stream.h), derived from its raw 64-bit output
// here rather than by std::uniform_*_distribution, whose results differ
// between standard libraries: the same seed gives the same world everywhere.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "tools/common/seed_stream.h"

namespace lagr::generate {

class GeneratorRandom {
 public:
  // One stream per (seed, salt): each part of a generator (layout, materials,
  // scenery, sun) draws from its own, so drawing more in one never shifts another.
  GeneratorRandom(uint64_t seed, uint64_t salt) : engine_(SeededStream(seed, salt)) {}

  // [0, 1) from the top 53 bits.
  double Unit() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  // [lo, hi), rounded to `step` (0: not rounded), so the file's numbers stay short.
  double Uniform(double lo, double hi, double step = 0.0);
  // lo..hi inclusive (hi - lo < 2^32: the modulo's bias is below 1e-9).
  int Int(int lo, int hi);
  bool Chance(double p) { return Unit() < p; }
  template <typename T>
  const T& Pick(const std::vector<T>& items) {
    return items[static_cast<size_t>(Int(0, static_cast<int>(items.size()) - 1))];
  }

 private:
  std::mt19937_64 engine_;
};

// A family's streams, salted apart from one salt of its own: the layout, the
// materials and the scenery (relief, trees, sun) each draw from their own.
struct FamilyStreams {
  FamilyStreams(uint64_t seed, uint64_t salt) : layout(seed, salt), materials(seed, salt + 1), scenery(seed, salt + 2) {}
  GeneratorRandom layout;
  GeneratorRandom materials;
  GeneratorRandom scenery;
};

}  // namespace lagr::generate
