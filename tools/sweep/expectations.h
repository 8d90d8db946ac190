// Course tests for users: the expectations of an experiment file checked
// against its sweep's statistics, and DIR/junit.xml (one testcase an
// expectation) for a CI to gate a change on a course. An expectation over
// cells that are not all complete is an error, not a pass: its numbers would
// rest on fewer seeds than the file asks for.
#pragma once

#include <string>
#include <vector>

#include "tools/sweep/sweep_statistics.h"

namespace lagr::tools {

struct ExpectationResult {
  Expectation expectation;
  bool passed = false;
  int incomplete_cells = 0;       // > 0: an error, whatever the numbers
  double measured = kNotANumber;  // the number compared: the `on` of the metric
  double point = kNotANumber;     // the metric's IQM (or value) for the message
  double ci_lower = kNotANumber;
  double ci_upper = kNotANumber;
  int n = 0;                      // seeds (or runs, for rates) behind it
  std::string message;            // one line: what, measured, interval, verdict
};

std::vector<ExpectationResult> CheckExpectations(const SweepStatistics& statistics);

// JUnit XML: one testsuite named after the experiment, one testcase an
// expectation (a <failure> when it failed, an <error> when cells were missing).
std::string JUnitXml(const std::string& experiment, const std::vector<ExpectationResult>& results);

}  // namespace lagr::tools
