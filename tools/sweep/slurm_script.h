// The Slurm job array of a sweep: DIR/sweep.sbatch runs one array task a cell
// (`lagr sweep-cell DIR INDEX`, the same single-cell execution as a local
// sweep, into the same cell folders, atomically), at most `concurrency` at
// once. The array lists only the cells not yet complete, so submitting again
// after some tasks failed runs just those. Cells that take their models from
// other cells go in a second array, DIR/sweep-carried.sbatch, submitted with a
// dependency on the first.
#pragma once

#include <string>
#include <vector>

namespace lagr::tools {

struct SlurmScriptOptions {
  std::string lagr_program;  // absolute: the tasks run it
  std::string sweep_dir;     // absolute: the tasks write there (shared storage on a real cluster)
  std::string job_name;
  std::vector<int> cells;    // the cell indices (DIR/cells.tsv) to run
  int concurrency = 8;       // the array's %K
  int cpus_per_task = 2;     // a course keeps about two cores busy
  double timeout_s = 3600.0; // per cell; the task's --time adds a margin
  std::string file_name = "sweep.sbatch";  // this script's name in sweep_dir, for its own comment
  // The cells take their models from cells of another array: submit this one
  // after that (`sbatch --dependency=afterany:JOBID`), as its comment says.
  std::string after_file{};
};

// "0-3,5,7-9%2": runs of consecutive indices as ranges.
std::string SlurmArraySpec(const std::vector<int>& cells, int concurrency);

std::string SlurmArrayScript(const SlurmScriptOptions& options);

}  // namespace lagr::tools
