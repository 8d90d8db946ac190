// RunCells: the cells of a sweep that are not complete, each as its own
// `lagr course` child process, at most `jobs` at a time, each killed after
// `timeout_s` of wall time. A cell that succeeds is published whole
// (cell_folder.h); one that exits non-zero, dies of a signal or times out is
// recorded as failed with the tail of its stderr, and the others go on.
// Complete cells are skipped, so a sweep that was stopped resumes where it
// was, and failed cells are tried again. A cell that takes its models from
// another cell (SweepCell::models_source_dir) starts once that cell is
// complete, and is recorded as failed when it is not and will not run here.
// Progress lines go to stderr: cells done, failed and left, and an estimate
// of the wall time left.
#pragma once

#include <string>
#include <vector>

#include "tools/sweep/sweep_cell.h"

namespace lagr::tools {

struct CellRunOptions {
  std::string lagr_program;  // the `lagr` executable the cells run
  int jobs = 1;
  double timeout_s = 3600.0;
  bool progress = true;
  double progress_period_s = 30.0;  // a progress line at least this often while cells run
};

struct CellRunReport {
  int skipped = 0;  // complete before this call
  int done = 0;     // completed by this call
  int failed = 0;   // failed in this call
};

// Throws ConfigError when a cell's folder holds results made with other
// arguments (CellState::kStale): mixing them would corrupt the summary.
CellRunReport RunCells(const std::string& sweep_dir, const std::vector<SweepCell>& cells,
                       const CellRunOptions& options);

// The default --jobs: cores / 2, at least 1 (a course keeps about two cores
// busy; docs/PERFORMANCE.md, "Sweeps").
int DefaultSweepJobs();

// A models source cell is complete: its folder holds results.json and the
// memory file the cells that take its models start from.
bool ModelsSourceComplete(const std::string& sweep_dir, const std::string& source_dir);

// Throws ConfigError naming the first stale cell.
void RefuseStaleCells(const std::string& sweep_dir, const std::vector<SweepCell>& cells);

}  // namespace lagr::tools
