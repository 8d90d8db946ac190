// SnapshotWriter: the observer of `lagr course --snapshots PERIOD_S`. Every
// PERIOD_S simulated seconds of a run it writes the world model's cost map as
// it is then, with the current plan (magenta) and the run's driven path so far
// (cyan), and the operator view of that camera tick:
// DIR/snapshots/runR_tSSSS.S_{map,view}.png.
#pragma once

#include <string>

#include "planner/planner_options.h"
#include "tools/course/course_observer.h"

namespace lagr::tools {

class SnapshotWriter : public CourseObserver {
 public:
  // `camera_period_s`: the camera tick's period; snapshots fall on ticks.
  SnapshotWriter(std::string out_dir, double period_s, double camera_period_s, planner::CostMapOptions cost_options);
  void OnCameraTick(const CameraTickView& view) override;
  void OnRunEnd(const RunResult& /*result*/, const onboard::OnboardStack& /*stack*/) override { run_ticks_ = 0; }

 private:
  const std::string dir_;
  const int every_ticks_;
  const planner::CostMapOptions cost_options_;
  int run_ticks_ = 0;
};

}  // namespace lagr::tools
