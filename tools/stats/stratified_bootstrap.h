// The stratified percentile bootstrap of Agarwal et al. (2021, "Deep
// reinforcement learning at the edge of the statistical precipice", §4.1)
// for an interval around an aggregate of few runs: every stratum (a world, or
// a world and a mode) is resampled with replacement within itself, keeping
// its size, the statistic is recomputed on each of `resamples` resampled data
// sets, and the interval is the (1 - confidence) / 2 and (1 + confidence) / 2
// quantiles of those replicates.
//
// A sample is one seed's values: the numbers that belong together (a seed's
// run 1 and run 3 times, or its learn and geometry times) are resampled
// together, which is what pairing by seed means.
//
// Deterministic: the resampling draws from SeededStream(seed, 0) by a fixed
// rule (no std:: distribution, whose algorithm the standard leaves open), so
// the same samples and seed give the same interval bytes on every machine.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

namespace lagr::stats {

using Sample = std::vector<double>;   // one seed's paired values
using Stratum = std::vector<Sample>;  // the seeds of one world (and mode)

struct BootstrapOptions {
  int resamples = 2000;      // rliable's default
  double confidence = 0.95;  // two-sided
  uint64_t seed = 0;         // give each statistic its own (seed_stream.h MixSeed)
};

struct Interval {
  double estimate = 0.0;  // the statistic on the data as they are
  double lower = 0.0;
  double upper = 0.0;
};

using Statistic = std::function<double(const std::vector<Stratum>& strata)>;

// The statistic and its interval. Replicates that are not finite (a ratio
// over an empty resample) are left out of the quantiles. Throws
// std::invalid_argument when a stratum is empty or options are out of range.
Interval StratifiedBootstrap(const std::vector<Stratum>& strata, const Statistic& statistic,
                             const BootstrapOptions& options);

// A uniform index in [0, n) from one 64-bit draw (Lemire's multiply-shift;
// its bias for n of a few dozen is below 1e-17).
uint64_t UniformIndex(uint64_t draw, uint64_t n);

}  // namespace lagr::stats
