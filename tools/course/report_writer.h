// ReportWriter: the observer that builds DIR/report.html (tools/course/
// course_report.h): a few operator views of every run, evenly spread over the
// run however long it turns out (candidates every view_period_s of a run's
// camera ticks, only when the learner runs: they show its classes), and at the
// end the runs' paths over the true map, the learned world model (also written
// as DIR/world_model.png) and the learned models.
#pragma once

#include <string>
#include <vector>

#include "planner/planner_options.h"
#include "sim/truth/ground_truth.h"
#include "sim/world/world.h"
#include "tools/course/course_observer.h"
#include "tools/course/course_report.h"

namespace lagr::tools {

struct ReportWriterSetup {
  std::string out_dir;
  int views_per_run = 2;
  double view_period_s = 5.0;
  double camera_period_s = 0.2;
  bool learner_runs = true;  // the mode's learner runs (appearance or far): operator views
  planner::CostMapOptions cost_options;
};

class ReportWriter : public CourseObserver {
 public:
  // `world` and `truth` must outlive the writer.
  ReportWriter(const sim::World& world, const sim::TrueMap& truth, ReportWriterSetup setup);
  void OnCameraTick(const CameraTickView& view) override;
  void OnRunEnd(const RunResult& result, const onboard::OnboardStack& stack) override;
  void OnCourseEnd(const CourseResults& results, const onboard::OnboardStack& stack) override;

 private:
  const sim::World& world_;
  const sim::TrueMap& truth_;
  const ReportWriterSetup setup_;
  const int view_every_ticks_;
  int run_ticks_ = 0;
  std::vector<ReportImage> run_views_;
  CourseReportInputs report_;
};

}  // namespace lagr::tools
