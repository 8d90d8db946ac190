// SampleClock: when a sensor of a given rate is due on a fixed-step simulation
// clock. A reading is due on step k (time k * step_s) when k * step_s has
// crossed a multiple of 1 / rate_hz since step k - 1. Integer step counts keep
// this exact over long runs (no accumulated floating-point drift).
#pragma once

#include <cmath>
#include <cstdint>
#include <random>

namespace lagr::vehicle {

class SampleClock {
 public:
  SampleClock(double rate_hz, double step_s) : rate_hz_(rate_hz), step_s_(step_s) {}
  // Step k >= 1 was just taken; true if a reading is due on it.
  bool Due(int64_t k) const { return Tick(k) > Tick(k - 1); }
  double period_s() const { return 1.0 / rate_hz_; }

 private:
  int64_t Tick(int64_t k) const {
    return static_cast<int64_t>(std::floor(static_cast<double>(k) * step_s_ * rate_hz_ + 1e-9));
  }
  double rate_hz_;
  double step_s_;
};

// A seeded generator per sensor: the stream of one sensor does not change when
// another sensor is added or sampled differently (SplitMix64 of seed and salt).
inline std::mt19937_64 SensorRng(uint64_t seed, uint64_t salt) {
  uint64_t z = seed + 0x9E3779B97F4A7C15ULL * (salt + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return std::mt19937_64(z ^ (z >> 31));
}

}  // namespace lagr::vehicle
