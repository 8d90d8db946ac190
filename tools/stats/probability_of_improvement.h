// The probability of improvement of Agarwal et al. (2021, "Deep reinforcement
// learning at the edge of the statistical precipice", §4.3): the chance that a
// run of X, drawn at random, beats a run of Y drawn at random, ties counting
// half -- the Mann-Whitney U statistic over all pairs, divided by their number.
// Here lower is better (run times): P(X < Y) + P(X = Y) / 2. Over several
// worlds it is the mean of the per-world values (rliable's average over tasks).
#pragma once

#include <vector>

namespace lagr::stats {

// Throws std::invalid_argument when either list is empty.
double ProbabilityOfImprovement(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace lagr::stats
