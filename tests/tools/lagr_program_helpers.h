// Shared by the tests that run the `lagr` program itself (the built binary,
// LAGR_BINARY_DIR/bin/lagr) in a child process and look at what it printed
// and its exit status.
#pragma once

#include <string>

namespace lagr::tools::testing {

struct ProgramRun {
  int exit_status = -1;  // -1 when the program did not exit normally (a signal: a crash)
  std::string out;
  std::string err;
};

// Runs `lagr ARGS` from the source tree, capturing stdout and stderr in `dir`
// (made if missing). ARGS is shell text: quote paths.
ProgramRun RunLagr(const std::string& args, const std::string& dir);

// An empty folder for one case: TempDir()/suite/name, removed first if there.
std::string FreshDir(const std::string& suite, const std::string& name);

}  // namespace lagr::tools::testing
