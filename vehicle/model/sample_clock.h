// SampleClock: when a sensor of a given rate is due on a fixed-step simulation
// clock. A reading is due on step k (time k * step_s) when k * step_s has
// crossed a multiple of 1 / rate_hz since step k - 1. Integer step counts keep
// this exact over long runs (no accumulated floating-point drift).
#pragma once

#include <cmath>
#include <cstdint>

namespace lagr::vehicle {

class SampleClock {
 public:
  SampleClock(double rate_hz, double step_s) : rate_hz_(rate_hz), step_s_(step_s) {}
  // Step k >= 1 was just taken; true if a reading is due on it.
  bool Due(int64_t k) const { return Tick(k) > Tick(k - 1); }
  double period_s() const { return 1.0 / rate_hz_; }

 private:
  int64_t Tick(int64_t k) const {
    return static_cast<int64_t>(std::floor(static_cast<double>(k) * step_s_ * rate_hz_ + 1e-9));
  }
  double rate_hz_;
  double step_s_;
};

}  // namespace lagr::vehicle
