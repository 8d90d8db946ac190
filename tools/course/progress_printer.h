// ProgressPrinter: the observer that prints a progress line to stderr every
// `period_s` simulated seconds of a run (run, time, distance to the goal,
// bumper hits, real-time factor) and a summary line when a run ends. On a
// terminal the running line is rewritten in place.
#pragma once

#include <chrono>
#include <cstdint>

#include "tools/course/course_observer.h"

namespace lagr::tools {

class ProgressPrinter : public CourseObserver {
 public:
  ProgressPrinter(int runs, double period_s, double step_s);
  void OnStep(const StepView& view) override;
  void OnRunEnd(const RunResult& result, const onboard::OnboardStack& stack) override;

 private:
  const int runs_;
  const int every_steps_;
  const bool tty_;
  int64_t step_ = 0;
  std::chrono::steady_clock::time_point run_wall_start_;  // wall time only for the real-time factor
};

}  // namespace lagr::tools
