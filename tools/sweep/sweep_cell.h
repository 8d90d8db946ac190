// SweepCell: one world x mode x seed of an experiment, run as one `lagr
// course` process (`lagr eval` for an experiment of task eval) into
// DIR/cells/<world>/<mode>/seed-<N>/. The cell list is written as
// DIR/cells.tsv, which a Slurm array task reads to find its cell (one line a
// cell: index, folder, then the `lagr` arguments).
#pragma once

#include <string>
#include <vector>

#include "tools/sweep/experiment.h"

namespace lagr::tools {

// The memory file a models source cell keeps (its last run's models), in its folder.
inline constexpr const char* kCellMemoryFile = "memory.lagrmem";

struct SweepCell {
  int index = 0;
  std::string world;                     // the world's folder name
  std::string mode;
  int seed = 0;
  std::string dir;                       // relative to the sweep folder: cells/<world>/<mode>/seed-<N>
  // After `lagr`: course WORLD --mode M --seed N --runs R --quiet ..., or
  // eval WORLD --seed N --quiet ... (task eval); no --out.
  std::vector<std::string> course_args;
  // A cell of a mode with models_from: the source cell's folder (relative to
  // the sweep folder), which must be complete before this cell can start.
  std::string models_source_dir{};
};

// Whether the cell runs `lagr eval` (an experiment of task eval) rather than `lagr course`.
bool IsEvalCell(const SweepCell& cell);

// The file whose presence in a cell's folder says its program succeeded:
// results.json for `lagr course`, eval.json for `lagr eval`.
const char* CellResultFile(const SweepCell& cell);

// Every cell, world-major, then mode, then seed, in the file's orders. A cell
// of a models source (world, mode) also keeps its memory file
// (`--memory {out}/memory.lagrmem`); a cell of a mode with models_from starts
// from its source cell's (`--models {sweep}/cells/W/M/seed-N/memory.lagrmem`),
// and has no cell on the source world itself (that would be its own course).
std::vector<SweepCell> ExpandCells(const Experiment& experiment);

// The cell's `lagr course` arguments with the placeholders filled in, and
// `--out out_dir` added.
std::vector<std::string> LaunchArguments(const SweepCell& cell, const std::string& sweep_dir,
                                         const std::string& out_dir);

std::string CellsTsv(const std::vector<SweepCell>& cells);
// Throws ConfigError naming the file and line when a line is malformed.
std::vector<SweepCell> ParseCellsTsv(const std::string& text, const std::string& file);

}  // namespace lagr::tools
