#include "tools/course/report_writer.h"

#include <algorithm>

#include <fmt/format.h>

#include "planner/planning/cost_map.h"
#include "planner/planning/cost_map_image.h"
#include "tools/common/atomic_file.h"
#include "tools/course/course_images.h"
#include "tools/course/course_simulation.h"

namespace lagr::tools {

ReportWriter::ReportWriter(const sim::World& world, const sim::TrueMap& truth, ReportWriterSetup setup)
    : world_(world),
      truth_(truth),
      setup_(std::move(setup)),
      view_every_ticks_(StepsPer(setup_.view_period_s, setup_.camera_period_s)) {}

void ReportWriter::OnCameraTick(const CameraTickView& v) {
  ++run_ticks_;
  if (!setup_.learner_runs || setup_.views_per_run <= 0 || run_ticks_ % view_every_ticks_ != 0) return;
  run_views_.push_back(
      {fmt::format("run {}, t = {:.1f} s", v.run, v.t_run_s),
       "left pair (looks right) | right pair (looks left); below: green = learned GROUND, red = OBSTACLE, "
       "paler beyond stereo range",
       OperatorViewPng(LeftImages(*v.tick), v.stack->learner().last_classifications())});
}

void ReportWriter::OnRunEnd(const RunResult& /*result*/, const onboard::OnboardStack& /*stack*/) {
  const int n = static_cast<int>(run_views_.size()), want = setup_.views_per_run;
  for (int k = 0; k < std::min(n, want); ++k) {
    const int i = n <= want ? k : static_cast<int>(static_cast<int64_t>(k + 1) * n / (want + 1));
    report_.operator_views.push_back(std::move(run_views_[static_cast<std::size_t>(i)]));
  }
  run_views_.clear();
  run_ticks_ = 0;
}

void ReportWriter::OnCourseEnd(const CourseResults& results, const onboard::OnboardStack& stack) {
  report_.results = results;
  std::vector<std::vector<Eigen::Vector2d>> paths;
  for (const auto& r : results.runs) paths.push_back(r.driven_path_W_m);
  report_.maps.push_back({"True map", "driven paths, one colour a run (legend above); start white, goal gold",
                          DrawPathsOnTrueMap(truth_, world_, paths, 2)});
  const planner::CostMap cost_map = planner::CostMap::FromWorldModel(stack.world_model(), setup_.cost_options);
  const std::string cost_png = setup_.out_dir + "/world_model.png";
  planner::Path last_driven;
  if (!stack.driven_paths().empty()) last_driven = stack.driven_paths().back();
  const planner::Path* planned = stack.navigator() ? &stack.navigator()->planned_path() : nullptr;
  planner::WriteCostMapPng(cost_png, cost_map, planned, &last_driven);
  const std::string cost_bytes = ReadFileToString(cost_png);
  report_.maps.push_back({"Learned world model", "cost after the last run; magenta: last plan, cyan: last driven path",
                          std::vector<uint8_t>(cost_bytes.begin(), cost_bytes.end())});
  for (const perception::Model& m : stack.learner().library().models()) {
    ReportModel rm;
    rm.id = m.id;
    rm.label_type = m.appearance.obstacle > m.appearance.ground ? "OBSTACLE" : "GROUND";
    rm.obstacle_probability = m.ObstacleProbability();
    rm.points = static_cast<int64_t>(m.associated_points);
    rm.shadow = m.shadow;
    const auto& h = m.normalized.h;
    rm.rg_hist.assign(h[perception::kRg].begin(), h[perception::kRg].end());
    rm.gb_hist.assign(h[perception::kGb].begin(), h[perception::kGb].end());
    rm.intensity_hist.assign(h[perception::kIntensity].begin(), h[perception::kIntensity].end());
    rm.lbp_hist.assign(h[perception::kLbp].begin(), h[perception::kLbp].end());
    rm.contrast = m.normalized.contrast;
    report_.models.push_back(rm);
  }
  WriteFileAtomically(setup_.out_dir + "/report.html", std::string_view(RenderCourseReportHtml(report_)));
}

}  // namespace lagr::tools
