// SweepCell: one world x mode x seed of an experiment, run as one `lagr
// course` process into DIR/cells/<world>/<mode>/seed-<N>/. The cell list is
// written as DIR/cells.tsv, which a Slurm array task reads to find its cell
// (one line a cell: index, folder, then the `lagr course` arguments).
#pragma once

#include <string>
#include <vector>

#include "tools/sweep/experiment.h"

namespace lagr::tools {

struct SweepCell {
  int index = 0;
  std::string world;                     // the world's folder name
  std::string mode;
  int seed = 0;
  std::string dir;                       // relative to the sweep folder: cells/<world>/<mode>/seed-<N>
  std::vector<std::string> course_args;  // after `lagr`: course WORLD --mode M --seed N --runs R --quiet ...; no --out
};

// Every cell, world-major, then mode, then seed, in the file's orders.
std::vector<SweepCell> ExpandCells(const Experiment& experiment);

std::string CellsTsv(const std::vector<SweepCell>& cells);
// Throws ConfigError naming the file and line when a line is malformed.
std::vector<SweepCell> ParseCellsTsv(const std::string& text, const std::string& file);

}  // namespace lagr::tools
