// The fixed split of generator seeds (docs/worlds.md, "Generated worlds"):
// seeds 1..999 are for tuning, 1000..1999 are held out. A default chosen by
// measurement is chosen on tuning seeds only; held-out seeds only report.
#pragma once

#include <cstdint>
#include <string>

namespace lagr::generate {

struct SeedSplit {
  static constexpr uint64_t kTuningFirst = 1;
  static constexpr uint64_t kTuningLast = 999;
  static constexpr uint64_t kHeldOutFirst = 1000;
  static constexpr uint64_t kHeldOutLast = 1999;
};

// "tuning", "held-out", or "outside the split".
inline std::string SeedSplitName(uint64_t seed) {
  if (seed >= SeedSplit::kTuningFirst && seed <= SeedSplit::kTuningLast) return "tuning";
  if (seed >= SeedSplit::kHeldOutFirst && seed <= SeedSplit::kHeldOutLast) return "held-out";
  return "outside the split";
}

}  // namespace lagr::generate
