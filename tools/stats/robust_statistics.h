// Point estimates for a handful of runs, as Agarwal et al. (2021, "Deep
// reinforcement learning at the edge of the statistical precipice", §4)
// recommend for few runs: the median, and the interquartile mean (IQM), the
// mean of the middle half, which is far less sensitive to one outlying run
// than the mean and uses more of the data than the median. Each takes its
// samples by value (they sort a copy) and throws std::invalid_argument on an
// empty list: an aggregate of nothing is a caller's mistake, not a value.
#pragma once

#include <vector>

namespace lagr::stats {

double Mean(const std::vector<double>& x);
// The middle value, or the mean of the two middle values.
double Median(std::vector<double> x);
// scipy.stats.trim_mean(x, 0.25), as rliable computes the IQM: drop
// floor(n / 4) samples from each end of the sorted list and average the rest
// (n < 4 drops nothing, so it is the mean).
double InterquartileMean(std::vector<double> x);
// The q-quantile (0 <= q <= 1) with linear interpolation between order
// statistics (numpy.percentile's default): Quantile(x, 0.5) == Median(x).
double Quantile(std::vector<double> x, double q);

}  // namespace lagr::stats
