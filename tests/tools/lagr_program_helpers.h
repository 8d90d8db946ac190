// Runs the built `lagr` program (LAGR_BINARY_DIR/bin/lagr) in a child process
// from the source tree, for the tests of its subcommands.
#pragma once

#include <string>

namespace lagr::tools {

struct ProgramRun {
  int exit_status = -1;
  std::string out;
  std::string err;
};

// Runs `lagr ARGS`, capturing stdout and stderr in files in `dir`.
ProgramRun RunLagr(const std::string& args, const std::string& dir);

}  // namespace lagr::tools
