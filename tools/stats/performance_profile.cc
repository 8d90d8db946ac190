#include "tools/stats/performance_profile.h"

namespace lagr::stats {

std::vector<double> PerformanceProfile(const std::vector<ProfileRun>& runs, const std::vector<double>& taus) {
  std::vector<double> fraction(taus.size(), 0.0);
  if (runs.empty()) return fraction;
  for (std::size_t k = 0; k < taus.size(); ++k) {
    int within = 0;
    for (const ProfileRun& r : runs) within += (r.reached && r.time_s <= taus[k]) ? 1 : 0;
    fraction[k] = static_cast<double>(within) / static_cast<double>(runs.size());
  }
  return fraction;
}

}  // namespace lagr::stats
