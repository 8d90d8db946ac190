#include "tools/generate/generator_random.h"

#include <cmath>

namespace lagr::generate {

double GeneratorRandom::Uniform(double lo, double hi, double step) {
  const double v = lo + (hi - lo) * Unit();
  if (step <= 0.0) return v;
  return std::round(v / step) * step;
}

int GeneratorRandom::Int(int lo, int hi) {
  const uint64_t span = static_cast<uint64_t>(static_cast<int64_t>(hi) - lo) + 1;
  return lo + static_cast<int>(engine_() % span);
}

}  // namespace lagr::generate
