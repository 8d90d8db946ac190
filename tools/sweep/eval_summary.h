// EvalSummary: the summary of an experiment of `task: eval` (each cell one
// `lagr eval`): per world group -- each world file alone, the generated worlds
// of one family pooled (FAMILY-*), and all of them -- the cells' point counts
// pooled, and for every metric of EvalMetrics() the median, the interquartile
// mean and its seeded stratified bootstrap 95 % interval over the cells
// (SweepStatistics::EvalMetricOf), a cell where the metric is undefined left
// out of it. summary.json and summary.csv of such a sweep are these
// (docs/experiments.md, "Evaluation experiments"); summary.html is
// sweep_report.h's.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tools/sweep/sweep_summary.h"

namespace lagr::tools {

std::vector<EvalGroupSummary> SummarizeEvalGroups(const SweepStatistics& statistics);

nlohmann::json EvalSummaryJson(const SweepSummary& summary);
// One row a group x metric.
std::string EvalSummaryCsv(const SweepSummary& summary);

}  // namespace lagr::tools
