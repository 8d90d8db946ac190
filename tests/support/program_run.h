// Running the built `lagr` (or any command) from a test: through /bin/sh from
// the source tree, stdout and stderr captured in files of a folder the test
// names, so a failing assertion can print what the program said.
#pragma once

#include <string>

namespace lagr::test_support {

struct ProgramRun {
  int exit_status = -1;  // -1 when it did not exit normally
  std::string out;
  std::string err;
};

// `command` is a shell command line run in the source folder.
ProgramRun RunCommand(const std::string& command, const std::string& capture_dir);

// The built lagr program, quoted for a command line.
std::string LagrProgram();
// Runs `lagr ARGS` (RunCommand of LagrProgram() and ARGS).
ProgramRun RunLagr(const std::string& args, const std::string& capture_dir);
std::string SourceDir();
// A file's bytes, or "" when it cannot be read (a program's capture not yet written).
std::string ReadFileIfThere(const std::string& path);
std::string BinaryDir();

// A fresh empty folder: LAGR_BINARY_DIR/test-tmp/NAME/SUITE.TEST (without
// SUITE.TEST outside a test, e.g. in SetUpTestSuite).
std::string FreshDir(const std::string& name);

}  // namespace lagr::test_support
