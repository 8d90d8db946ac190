#include "tools/stats/stratified_bootstrap.h"

#include <cmath>
#include <stdexcept>

#include "tools/common/seed_stream.h"
#include "tools/stats/robust_statistics.h"

namespace lagr::stats {

uint64_t UniformIndex(uint64_t draw, uint64_t n) {
  return static_cast<uint64_t>((static_cast<unsigned __int128>(draw) * n) >> 64);
}

Interval StratifiedBootstrap(const std::vector<Stratum>& strata, const Statistic& statistic,
                             const BootstrapOptions& options) {
  if (strata.empty()) throw std::invalid_argument("bootstrap of no strata");
  for (const Stratum& s : strata) {
    if (s.empty()) throw std::invalid_argument("bootstrap of an empty stratum");
  }
  if (options.resamples < 1 || !(options.confidence > 0.0 && options.confidence < 1.0)) {
    throw std::invalid_argument("bootstrap options out of range");
  }
  Interval out;
  out.estimate = statistic(strata);
  std::mt19937_64 rng = SeededStream(options.seed, 0);
  std::vector<Stratum> resampled = strata;
  std::vector<double> replicates;
  replicates.reserve(options.resamples);
  for (int b = 0; b < options.resamples; ++b) {
    for (std::size_t s = 0; s < strata.size(); ++s) {
      for (std::size_t i = 0; i < strata[s].size(); ++i) resampled[s][i] = strata[s][UniformIndex(rng(), strata[s].size())];
    }
    const double v = statistic(resampled);
    if (std::isfinite(v)) replicates.push_back(v);
  }
  if (replicates.empty()) {
    out.lower = out.upper = std::nan("");
    return out;
  }
  const double tail = (1.0 - options.confidence) / 2.0;
  out.lower = Quantile(replicates, tail);
  out.upper = Quantile(std::move(replicates), 1.0 - tail);
  return out;
}

}  // namespace lagr::stats
