// The sweep's summary.html: one self-contained page (no scripts, no external
// files, inline SVG) in the style of a course's report.html: the expectations,
// per world a table of every mode's reached-goal rate and per-run IQM times
// with their 95 % intervals, a strip plot of every seed's run times per run
// index, and a performance profile of the last run; the paired comparisons,
// the attribution table, and every cell with a link to its own report.html.
#pragma once

#include <string>

#include "tools/sweep/sweep_summary.h"

namespace lagr::tools {

std::string RenderSweepReportHtml(const SweepSummary& summary);

}  // namespace lagr::tools
