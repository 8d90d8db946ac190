#include "tools/stats/probability_of_improvement.h"

#include <stdexcept>

namespace lagr::stats {

double ProbabilityOfImprovement(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.empty() || y.empty()) throw std::invalid_argument("probability of improvement of no samples");
  double wins = 0.0;
  for (double a : x) {
    for (double b : y) wins += a < b ? 1.0 : (a == b ? 0.5 : 0.0);
  }
  return wins / (static_cast<double>(x.size()) * static_cast<double>(y.size()));
}

}  // namespace lagr::stats
