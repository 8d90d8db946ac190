// LogRecorder: the observer that writes DIR/robot_log.db (`lagr course
// --record`): the robot's input stream and outputs as they pass, the course
// task and the configuration the onboard software ran with, so that
// `lagr replay` needs nothing but the log (tools/log/robot_log.h).
#pragma once

#include <memory>
#include <string>

#include "tools/course/course_observer.h"
#include "tools/log/robot_log.h"

namespace lagr::tools {

struct LogRecorderSetup {
  std::string world_name;
  onboard::OnboardMode mode = onboard::LearnMode();
  std::string models_digest;       // of the learner state run 1 started from (--models); empty: none
  CourseTask task;
  std::string vehicle_yaml_text;   // the configuration files' text, as the stack loaded them
  std::string planner_yaml_text;
  bool ideal_stereo = false;
  // How the simulated cameras made the images (for people: the replay reads
  // the images, not these): the exposure in force, which `--exposure` may
  // have changed from what vehicle_yaml_text says.
  std::string camera_exposure;
};

class LogRecorder : public CourseObserver {
 public:
  LogRecorder(const std::string& path, const LogRecorderSetup& setup);
  void OnInput(int run, const RobotInput& input) override { writer_.Write(run, input); }
  void OnOutput(int run, const RobotOutput& output) override { writer_.Write(run, output); }
  // Stores the completed runs and the output digest so far and commits: what a
  // replay of a log cut short by a killed course checks (docs/logs.md).
  void OnRunEnd(const RunResult& rr, const onboard::OnboardStack& stack) override;
  // Stores the run count and the live output digest, and commits the log.
  void OnCourseEnd(const CourseResults& results, const onboard::OnboardStack& stack) override;

 private:
  RobotLogWriter writer_;
};

}  // namespace lagr::tools
