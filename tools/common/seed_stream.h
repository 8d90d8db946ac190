// Seeded random streams: every consumer of randomness gets a stream of its own,
// derived from the course seed and a salt naming the consumer, so that adding or
// reordering one consumer never shifts another's numbers.
#pragma once

#include <cstdint>
#include <random>

namespace lagr {

// SplitMix64's finaliser of seed + golden * (salt + 1): independent 64-bit
// sub-seeds for distinct salts.
constexpr uint64_t MixSeed(uint64_t seed, uint64_t salt) {
  uint64_t z = seed + 0x9E3779B97F4A7C15ULL * (salt + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

// One step of SplitMix64 from state x (MixSeed with salt 0).
constexpr uint64_t SplitMix64(uint64_t x) { return MixSeed(x, 0); }

// A Mersenne Twister seeded from (seed, salt).
inline std::mt19937_64 SeededStream(uint64_t seed, uint64_t salt) { return std::mt19937_64(MixSeed(seed, salt)); }

}  // namespace lagr
