// SensorFaults: a FaultSchedule (vehicle/model/fault_schedule.h) at work on one
// course. At the start of each run it lays out that run's fault windows (the
// scheduled ones, and the random ones drawn up to the run's time limit); the
// simulated sensors then ask it, at each reading's time, what is wrong with
// them. It touches nothing but sensor outputs, and keeps the list of what it
// injected for the results.
//
// Random faults: entry i of kind K draws from the stream (course seed, run, K,
// n), n the entry's place among the entries of kind K (tools/common/seed_stream.h):
// adding or removing an entry of one kind leaves every other kind's draws as
// they were.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "vehicle/model/fault_schedule.h"

namespace lagr::vehicle {

// One fault as it struck a run: a window of run time, and for the camera kinds
// the camera ticks it hit.
struct InjectedFault {
  FaultKind kind = FaultKind::kGpsOutage;
  int entry = 0;          // index in the schedule
  double start_s = 0.0;   // run time
  double end_s = 0.0;
  int ticks = 0;          // camera ticks dropped or delayed (camera_drop, camera_late)
};

// What happens to one camera tick.
struct CameraTickFate {
  bool dropped = false;
  double delay_s = 0.0;   // > 0: delivered this much later
};

class SensorFaults {
 public:
  SensorFaults(FaultSchedule schedule, uint64_t course_seed);

  // Lays out run `run`'s windows, from run time 0 to horizon_s.
  void StartRun(int run, double horizon_s);

  // At run time t_s.
  bool GpsOut(double t_s) const;
  Eigen::Vector2d GpsOffset(double t_s) const;   // east, north; zero when no jump
  Eigen::Vector3d GyroBias(double t_s) const;    // vehicle frame; zero when none
  bool EncodersOut(double t_s) const;
  bool BumperStuck(double t_s) const;
  bool PairLost(double t_s, int pair) const;
  // The fate of the camera tick captured at t_s; draws the per-tick chances
  // (call once per tick, in time order) and counts the ticks hit.
  CameraTickFate CameraTick(double t_s);

  // What struck the current run up to run time end_s: windows that began by
  // then (cut at end_s), per-tick faults that hit a tick; in schedule order.
  std::vector<InjectedFault> Injected(double end_s) const;

  const FaultSchedule& schedule() const { return schedule_; }

 private:
  struct Window {
    int entry = 0;
    double start_s = 0.0;
    double end_s = 0.0;
    bool Covers(double t_s) const { return t_s >= start_s && t_s < end_s; }
  };
  bool Active(FaultKind kind, double t_s) const;

  const FaultSchedule schedule_;
  const uint64_t course_seed_;
  int run_ = 0;
  std::vector<Window> windows_;             // this run's, by entry then time
  std::vector<std::mt19937_64> tick_rngs_;  // per entry (used by probability entries)
  std::vector<int> ticks_hit_;              // per entry
  std::vector<double> first_tick_s_, last_tick_s_;
};

}  // namespace lagr::vehicle
