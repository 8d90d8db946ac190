// TraceWriter: the observer that writes DIR/trace.csv (`lagr course --trace`):
// one row per control tick of every run with the true and the estimated pose,
// the command, the navigator's status, reflex events and replans (columns:
// docs/course.md). The file is rewritten whole after every run.
#pragma once

#include <string>

#include "tools/course/course_observer.h"

namespace lagr::tools {

class TraceWriter : public CourseObserver {
 public:
  explicit TraceWriter(std::string path);
  void OnControlTick(const ControlTickView& view) override;
  void OnRunEnd(const RunResult& result, const onboard::OnboardStack& stack) override;

 private:
  const std::string path_;
  std::string csv_;
};

}  // namespace lagr::tools
