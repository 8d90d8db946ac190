#include "vehicle/model/sensor_faults.h"

#include <cmath>

#include "tools/common/seed_stream.h"

namespace lagr::vehicle {
namespace {

// Salt of the fault streams, apart from every other consumer of the course seed.
constexpr uint64_t kFaultSalt = 0xFA017ULL;

}  // namespace

SensorFaults::SensorFaults(FaultSchedule schedule, uint64_t course_seed)
    : schedule_(std::move(schedule)), course_seed_(course_seed) {
  FaultSchedule::Declaration().Validate(schedule_);
}

void SensorFaults::StartRun(int run, double horizon_s) {
  run_ = run;
  windows_.clear();
  const std::size_t n = schedule_.faults.size();
  tick_rngs_.assign(n, std::mt19937_64());
  ticks_hit_.assign(n, 0);
  first_tick_s_.assign(n, 0.0);
  last_tick_s_.assign(n, 0.0);
  const uint64_t run_seed = MixSeed(MixSeed(course_seed_, kFaultSalt), static_cast<uint64_t>(run));
  std::vector<int> nth_of_kind(FaultKindNames().size(), 0);
  for (std::size_t i = 0; i < n; ++i) {
    const FaultSpec& f = schedule_.faults[i];
    const auto kind = static_cast<uint64_t>(f.kind);
    const auto nth = static_cast<uint64_t>(nth_of_kind[kind]++);
    std::mt19937_64 rng = SeededStream(run_seed, kind * 1024 + nth);
    if (f.run != 0 && f.run != run) continue;
    const int entry = static_cast<int>(i);
    if (f.at_s) {
      windows_.push_back({entry, *f.at_s, *f.at_s + f.duration_s});
    } else if (f.rate_per_min) {
      // Poisson starts; a start inside a window of the same entry extends nothing.
      std::exponential_distribution<double> gap_s(*f.rate_per_min / 60.0);
      double t = gap_s(rng);
      while (t < horizon_s) {
        windows_.push_back({entry, t, t + f.duration_s});
        t += f.duration_s + gap_s(rng);
      }
    } else {
      tick_rngs_[i] = std::move(rng);
    }
  }
}

bool SensorFaults::Active(FaultKind kind, double t_s) const {
  for (const Window& w : windows_) {
    if (schedule_.faults[static_cast<std::size_t>(w.entry)].kind == kind && w.Covers(t_s)) return true;
  }
  return false;
}

bool SensorFaults::GpsOut(double t_s) const { return Active(FaultKind::kGpsOutage, t_s); }
bool SensorFaults::EncodersOut(double t_s) const { return Active(FaultKind::kEncoderDropout, t_s); }
bool SensorFaults::BumperStuck(double t_s) const { return Active(FaultKind::kBumperStuck, t_s); }

Eigen::Vector2d SensorFaults::GpsOffset(double t_s) const {
  Eigen::Vector2d offset = Eigen::Vector2d::Zero();
  for (const Window& w : windows_) {
    const FaultSpec& f = schedule_.faults[static_cast<std::size_t>(w.entry)];
    if (f.kind == FaultKind::kGpsJump && w.Covers(t_s)) offset += Eigen::Vector2d(f.offset_east_m, f.offset_north_m);
  }
  return offset;
}

Eigen::Vector3d SensorFaults::GyroBias(double t_s) const {
  Eigen::Vector3d bias = Eigen::Vector3d::Zero();
  for (const Window& w : windows_) {
    const FaultSpec& f = schedule_.faults[static_cast<std::size_t>(w.entry)];
    if (f.kind == FaultKind::kGyroBias && w.Covers(t_s)) bias.z() += f.gyro_bias_radps;
  }
  return bias;
}

bool SensorFaults::PairLost(double t_s, int pair) const {
  for (const Window& w : windows_) {
    const FaultSpec& f = schedule_.faults[static_cast<std::size_t>(w.entry)];
    if (f.kind == FaultKind::kPairLost && f.pair == pair && w.Covers(t_s)) return true;
  }
  return false;
}

CameraTickFate SensorFaults::CameraTick(double t_s) {
  CameraTickFate fate;
  for (std::size_t i = 0; i < schedule_.faults.size(); ++i) {
    const FaultSpec& f = schedule_.faults[i];
    if (!IsPerTick(f.kind) || (f.run != 0 && f.run != run_)) continue;
    bool hit = false;
    if (f.probability) {
      // One draw a tick, whatever the other faults did, so the stream stays in step.
      hit = std::uniform_real_distribution<double>(0.0, 1.0)(tick_rngs_[i]) < *f.probability;
    } else {
      for (const Window& w : windows_) hit = hit || (w.entry == static_cast<int>(i) && w.Covers(t_s));
    }
    if (!hit) continue;
    if (ticks_hit_[i]++ == 0) first_tick_s_[i] = t_s;
    last_tick_s_[i] = t_s;
    if (f.kind == FaultKind::kCameraDrop) fate.dropped = true;
    if (f.kind == FaultKind::kCameraLate) fate.delay_s = std::max(fate.delay_s, f.delay_s);
  }
  return fate;
}

std::vector<InjectedFault> SensorFaults::Injected(double end_s) const {
  std::vector<InjectedFault> out;
  for (std::size_t i = 0; i < schedule_.faults.size(); ++i) {
    const FaultSpec& f = schedule_.faults[i];
    const int entry = static_cast<int>(i);
    if (f.probability) {
      if (ticks_hit_[i] > 0) out.push_back({f.kind, entry, first_tick_s_[i], last_tick_s_[i], ticks_hit_[i]});
      continue;
    }
    for (const Window& w : windows_) {
      if (w.entry != entry || w.start_s > end_s) continue;
      InjectedFault injected{f.kind, entry, w.start_s, std::min(w.end_s, end_s), 0};
      // The camera kinds' ticks are counted per entry; they go with its first window.
      if (IsPerTick(f.kind) && (out.empty() || out.back().entry != entry)) injected.ticks = ticks_hit_[i];
      out.push_back(injected);
    }
  }
  return out;
}

}  // namespace lagr::vehicle
