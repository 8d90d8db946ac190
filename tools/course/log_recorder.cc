#include "tools/course/log_recorder.h"

namespace lagr::tools {

LogRecorder::LogRecorder(const std::string& path, const LogRecorderSetup& setup) : writer_(path) {
  writer_.SetMetadata("world", setup.world_name);
  writer_.SetMetadata("mode", ToString(setup.mode));
  writer_.SetMetadata("components", setup.mode.components.ToString());
  if (!setup.models_digest.empty()) writer_.SetMetadata("models_digest", setup.models_digest);
  writer_.SetCourseTask(setup.task);
  writer_.SetMetadata("vehicle_yaml", setup.vehicle_yaml_text);
  writer_.SetMetadata("planner_yaml", setup.planner_yaml_text);
  writer_.SetMetadata("stereo_mode", setup.ideal_stereo ? "ideal" : "sgbm");
  writer_.SetMetadata("camera_exposure", setup.camera_exposure);
  writer_.SetMetadata("completed_runs", "0");  // marks a course's log unfinished until it ends (docs/logs.md)
}

void LogRecorder::OnRunEnd(const RunResult& rr, const onboard::OnboardStack& /*stack*/) {
  // What a replay of an unfinished log checks: the runs up to this one.
  writer_.SetMetadata("completed_runs", std::to_string(rr.run));
  writer_.SetMetadata("completed_output_digest", rr.output_digest);
  writer_.Commit();
}

void LogRecorder::OnCourseEnd(const CourseResults& results, const onboard::OnboardStack& /*stack*/) {
  writer_.SetMetadata("runs", std::to_string(results.runs.size()));
  writer_.SetMetadata("learner_output_digest", results.output_digest);
  writer_.Close();
}

}  // namespace lagr::tools
