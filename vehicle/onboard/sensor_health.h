// SensorHealth: what the onboard software noticed of its sensors during a run,
// from what they delivered and nothing else (it is never told of faults): the
// pose filter's GPS and encoder figures, the camera ticks that came missing,
// late or short of a pair, and the bumper it took for stuck. The course
// runner reports it per run in results.json beside the faults injected
// (docs/faults.md).
#pragma once

#include "perception/pose/pose_filter.h"

namespace lagr::onboard {

struct SensorHealth {
  perception::PoseFilterHealth pose;
  int camera_ticks = 0;            // ticks received
  int camera_ticks_missing = 0;    // gaps in the tick stamps, in tick periods, that no late tick filled
  int camera_ticks_late = 0;       // stamped more than kLateTick_s before the newest reading
  double max_tick_age_s = 0.0;     // the oldest a tick was on arrival
  int pair_frames_missing = 0;     // frames of a pair seen before, absent from a tick
  int bumper_stuck_detections = 0;
  double bumper_ignored_s = 0.0;

  // A tick older than this on arrival is late: it is processed with the pose
  // estimate of its capture time.
  static constexpr double kLateTick_s = 0.1;
};

}  // namespace lagr::onboard
