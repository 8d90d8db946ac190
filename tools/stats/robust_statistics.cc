#include "tools/stats/robust_statistics.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace lagr::stats {
namespace {

void RequireSamples(const std::vector<double>& x, const char* what) {
  if (x.empty()) throw std::invalid_argument(std::string(what) + " of no samples");
}

}  // namespace

double Mean(const std::vector<double>& x) {
  RequireSamples(x, "mean");
  return std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
}

double Median(std::vector<double> x) {
  RequireSamples(x, "median");
  return Quantile(std::move(x), 0.5);
}

double InterquartileMean(std::vector<double> x) {
  RequireSamples(x, "interquartile mean");
  std::sort(x.begin(), x.end());
  const std::size_t cut = x.size() / 4;  // int(0.25 * n), as scipy's trim_mean
  return std::accumulate(x.begin() + cut, x.end() - cut, 0.0) / static_cast<double>(x.size() - 2 * cut);
}

double Quantile(std::vector<double> x, double q) {
  RequireSamples(x, "quantile");
  if (!(q >= 0.0 && q <= 1.0)) throw std::invalid_argument("quantile outside [0, 1]");
  std::sort(x.begin(), x.end());
  const double position = q * static_cast<double>(x.size() - 1);
  const std::size_t below = static_cast<std::size_t>(std::floor(position));
  const std::size_t above = std::min(below + 1, x.size() - 1);
  const double fraction = position - static_cast<double>(below);
  return x[below] + (x[above] - x[below]) * fraction;
}

}  // namespace lagr::stats
