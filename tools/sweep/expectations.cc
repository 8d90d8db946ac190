#include "tools/sweep/expectations.h"

#include <cmath>

#include <fmt/format.h>

#include "tools/common/markup_escape.h"

namespace lagr::tools {
namespace {

ExpectationResult Check(const SweepStatistics& s, const Expectation& x) {
  ExpectationResult r;
  r.expectation = x;
  r.incomplete_cells = s.IncompleteCells(x.world, x.mode) + (x.baseline.empty() ? 0 : s.IncompleteCells(x.world, x.baseline));
  const int run = x.run > 0 ? x.run : s.experiment().runs;  // time metrics: the last run by default
  Estimate e;
  Rate rate;
  bool is_rate = false;
  if (s.experiment().task == ExperimentTask::kEval) {
    e = s.EvalMetricOf(x.world, x.metric);
  } else if (x.metric == "reached_goal_rate") {
    rate = s.ReachedGoalRate(x.world, x.mode, x.run);  // run 0: every run
    is_rate = true;
  } else if (x.metric == "time_s") {
    e = s.TimeAt(x.world, x.mode, run);
  } else if (x.metric == "time_ratio") {
    e = s.Compare(x.world, x.mode, x.baseline, run).time_ratio;
  } else if (x.metric == "probability_of_improvement") {
    const ModeComparison c = s.Compare(x.world, x.mode, x.baseline, run);
    rate = c.probability_of_improvement;
    rate.n = c.paired_seeds;
    is_rate = true;
  } else {  // runK_over_run1
    e = s.RatioToRun1(x.world, x.mode, x.run);
  }
  r.point = is_rate ? rate.value : e.iqm;
  r.ci_lower = is_rate ? rate.ci_lower : e.ci_lower;
  r.ci_upper = is_rate ? rate.ci_upper : e.ci_upper;
  r.n = is_rate ? rate.n : e.n;
  if (x.on == "median") {
    r.measured = e.median;
  } else if (x.on == "ci_lower") {
    r.measured = r.ci_lower;
  } else if (x.on == "ci_upper") {
    r.measured = r.ci_upper;
  } else {
    r.measured = r.point;  // iqm or value
  }
  const bool finite = std::isfinite(r.measured);
  r.passed = r.incomplete_cells == 0 && finite && (!x.at_most || r.measured <= *x.at_most) &&
             (!x.at_least || r.measured >= *x.at_least);
  std::string verdict = r.passed ? "passed" : "FAILED";
  if (r.incomplete_cells > 0) verdict = fmt::format("ERROR: {} cells not complete", r.incomplete_cells);
  if (r.incomplete_cells == 0 && !finite) verdict = "ERROR: no value (no complete cells to measure)";
  r.message = fmt::format("{}: measured {:.4g} ({} {:.4g}, 95 % CI [{:.4g}, {:.4g}], n = {}): {}", x.Describe(),
                          r.measured, is_rate ? "value" : "IQM", r.point, r.ci_lower, r.ci_upper, r.n, verdict);
  return r;
}

}  // namespace

std::vector<ExpectationResult> CheckExpectations(const SweepStatistics& statistics) {
  std::vector<ExpectationResult> out;
  for (const Expectation& x : statistics.experiment().expectations) out.push_back(Check(statistics, x));
  return out;
}

std::string JUnitXml(const std::string& experiment, const std::vector<ExpectationResult>& results) {
  int failures = 0, errors = 0;
  for (const ExpectationResult& r : results) {
    if (r.passed) continue;
    (r.incomplete_cells > 0 || !std::isfinite(r.measured) ? errors : failures)++;
  }
  std::string xml = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  xml += fmt::format("<testsuites name=\"lagr sweep\" tests=\"{}\" failures=\"{}\" errors=\"{}\">\n", results.size(),
                     failures, errors);
  xml += fmt::format("  <testsuite name=\"{}\" tests=\"{}\" failures=\"{}\" errors=\"{}\" skipped=\"0\">\n",
                     EscapeMarkup(experiment), results.size(), failures, errors);
  for (const ExpectationResult& r : results) {
    xml += fmt::format("    <testcase classname=\"lagr.sweep.{}\" name=\"{}\"", EscapeMarkup(experiment),
                       EscapeMarkup(r.expectation.Describe()));
    if (r.passed) {
      xml += "/>\n";
      continue;
    }
    const char* kind = (r.incomplete_cells > 0 || !std::isfinite(r.measured)) ? "error" : "failure";
    xml += fmt::format(">\n      <{0} type=\"expectation\" message=\"{1}\">{1}\n{2}</{0}>\n    </testcase>\n", kind,
                       EscapeMarkup(r.message), EscapeMarkup(r.expectation.location));
  }
  xml += "  </testsuite>\n</testsuites>\n";
  return xml;
}

}  // namespace lagr::tools
