// Performance profiles (Agarwal et al. 2021, "Deep reinforcement learning at
// the edge of the statistical precipice", §4.2; Dolan and Moré 2002): for
// each threshold tau, the fraction of runs that did at least that well. With
// run times, lower is better: the fraction of runs that reached the goal
// within tau seconds, an empirical distribution function that shows the whole
// spread of runs rather than one aggregate.
#pragma once

#include <vector>

namespace lagr::stats {

struct ProfileRun {
  double time_s = 0.0;
  bool reached = false;  // a run that did not reach the goal is never within any tau
};

// fraction[k] = share of `runs` that reached the goal with time_s <= taus[k];
// empty runs give zeros.
std::vector<double> PerformanceProfile(const std::vector<ProfileRun>& runs, const std::vector<double>& taus);

}  // namespace lagr::stats
