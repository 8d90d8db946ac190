// CourseObserver: what watches a course beside the simulation loop without
// taking part in it: the robot log recorder, the trace, snapshots, progress
// lines, the report, and evaluation hooks (lagr eval). The course runner calls
// every observer at the same points of the loop, in the order they were given;
// an observer sees the robot's input stream, the onboard stack's outputs, and
// the ground truth the runner holds, and changes none of them.
#pragma once

#include <functional>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "planner/driving/navigator.h"
#include "sim/render/renderer.h"
#include "tools/course/course_results.h"
#include "vehicle/interface/robot_stream.h"
#include "vehicle/onboard/onboard_stack.h"

namespace lagr::tools {

// Before run 1, the onboard stack built: what the robot is told and how its
// software is configured (an evaluation builds shadow stacks from these).
struct CourseStartView {
  const CourseTask* task = nullptr;
  const onboard::OnboardConfig* config = nullptr;
  const onboard::OnboardMode* mode = nullptr;
  const onboard::OnboardStack* stack = nullptr;
};

// The stack right after it processed a camera tick.
struct CameraTickView {
  int run = 1;
  double t_run_s = 0.0;                                  // since the run started
  const CameraTick* tick = nullptr;
  const std::vector<sim::RenderedView>* left_truth = nullptr;  // per pair; empty unless an observer wants truth
  const onboard::OnboardStack* stack = nullptr;
  const RunResult* so_far = nullptr;   // the referee's metrics up to the previous step
  // Per light variant of the course (CourseRunOptions::light_variants), this
  // tick rendered under its light; empty without variants.
  const std::vector<CameraTick>* light_ticks = nullptr;
};

// A control tick's outcome.
struct ControlTickView {
  int run = 1;
  double t_run_s = 0.0;
  const planner::NavigatorOutput* output = nullptr;
  Eigen::Isometry3d X_WV_true = Eigen::Isometry3d::Identity();
  const onboard::OnboardStack* stack = nullptr;
};

// The run so far, after each physics step.
struct StepView {
  int run = 1;
  double t_run_s = 0.0;
  const RunResult* so_far = nullptr;   // the referee's metrics
  double to_goal_m = 0.0;
};

class CourseObserver {
 public:
  virtual ~CourseObserver() = default;
  // True if OnCameraTick needs the left eyes' truth (depth and labels).
  virtual bool wants_camera_truth() const { return false; }
  virtual void OnCourseStart(const CourseStartView& /*view*/) {}
  // Every message of the input stream, as the stack receives it (after it has).
  virtual void OnInput(int /*run*/, const RobotInput& /*input*/) {}
  // Every output of the stack at a control tick (as a log records it).
  virtual void OnOutput(int /*run*/, const RobotOutput& /*output*/) {}
  virtual void OnCameraTick(const CameraTickView& /*view*/) {}
  virtual void OnControlTick(const ControlTickView& /*view*/) {}
  virtual void OnStep(const StepView& /*view*/) {}
  // After the stack received RunEnd; `result` is complete but for the wall time.
  virtual void OnRunEnd(const RunResult& /*result*/, const onboard::OnboardStack& /*stack*/) {}
  // After the last run, with every run's result.
  virtual void OnCourseEnd(const CourseResults& /*results*/, const onboard::OnboardStack& /*stack*/) {}
};

// Calls a function at every camera tick, with the left eyes' truth (evaluation
// hooks: lagr eval, tests).
class CameraTickHook : public CourseObserver {
 public:
  explicit CameraTickHook(std::function<void(const CameraTickView&)> fn) : fn_(std::move(fn)) {}
  bool wants_camera_truth() const override { return true; }
  void OnCameraTick(const CameraTickView& view) override { fn_(view); }

 private:
  std::function<void(const CameraTickView&)> fn_;
};

}  // namespace lagr::tools
