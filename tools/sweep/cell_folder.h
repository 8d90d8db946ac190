// CellFolder: a cell's folder in the sweep folder appears whole or not at
// all. A course runs into a hidden temporary folder beside the cell's
// (DIR/cells/<world>/<mode>/.seed-<N>.tmp.<host>.<pid>.<k>, on the same file
// system), which is renamed into place only when `lagr course` succeeded; a
// failure leaves the cell's folder holding failed.json alone (written
// atomically), which a later sweep replaces when the cell succeeds. A complete
// cell holds cell.json, the `lagr course` arguments it was run with, so that
// a sweep finding results made with other arguments refuses to mix them.
#pragma once

#include <string>

#include "tools/sweep/sweep_cell.h"

namespace lagr::tools {

enum class CellState {
  kMissing,   // never run, or its temporary folder was abandoned
  kComplete,  // results.json (eval.json for `lagr eval`: CellResultFile), and cell.json with this cell's arguments
  kFailed,    // failed.json
  kStale,     // results.json (eval.json) made with other arguments than this cell's
};

const char* ToString(CellState state);

CellState ReadCellState(const std::string& sweep_dir, const SweepCell& cell);

// What became of a cell that did not succeed.
struct CellFailure {
  std::string reason;       // "exit status 2", "killed by signal 11", "timed out after 60 s", ...
  int exit_status = -1;     // -1 when it did not exit by itself
  int signal = 0;
  bool timed_out = false;
  double wall_s = 0.0;
  std::string stderr_tail;  // the last lines of the course's stderr
  std::string stdout_tail;
};

// Creates a fresh temporary folder for the cell holding cell.json; returns its path.
std::string MakeTemporaryCellFolder(const std::string& sweep_dir, const SweepCell& cell);
// Renames the temporary folder into the cell's place, replacing a failed attempt.
void PublishCellFolder(const std::string& sweep_dir, const SweepCell& cell, const std::string& temporary);
// Writes the cell's failed.json (its folder then holds only that); removes `temporary`.
void RecordCellFailure(const std::string& sweep_dir, const SweepCell& cell, const CellFailure& failure,
                       const std::string& temporary);
// Removes the cell's temporary folders left by sweeps that were killed (not
// while another process runs the same cell: one sweep per folder at a time).
void RemoveAbandonedTemporaries(const std::string& sweep_dir, const SweepCell& cell);

// The last `count` non-empty lines of a text joined by " | ", for one-line
// messages (a program's error is often followed by a hint line).
std::string LastLinesOf(const std::string& text, int count);

// The last `max_lines` lines of a text file (at most 8 KB of it); "" when absent.
std::string TailOfFile(const std::string& path, int max_lines);

}  // namespace lagr::tools
