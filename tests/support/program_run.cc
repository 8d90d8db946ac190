#include "tests/support/program_run.h"

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

namespace lagr::test_support {
namespace {

namespace fs = std::filesystem;

}  // namespace

std::string ReadFileIfThere(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string SourceDir() { return LAGR_SOURCE_DIR; }
std::string BinaryDir() { return LAGR_BINARY_DIR; }
std::string LagrProgram() { return std::string("'") + LAGR_BINARY_DIR + "/bin/lagr'"; }

ProgramRun RunLagr(const std::string& args, const std::string& capture_dir) {
  return RunCommand(LagrProgram() + " " + args, capture_dir);
}

ProgramRun RunCommand(const std::string& command, const std::string& capture_dir) {
  fs::create_directories(capture_dir);
  const std::string out_path = capture_dir + "/stdout.txt";
  const std::string err_path = capture_dir + "/stderr.txt";
  const std::string line = "cd '" + SourceDir() + "' && " + command + " >'" + out_path + "' 2>'" + err_path + "'";
  const int raw = std::system(line.c_str());
  ProgramRun r;
  r.exit_status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = ReadFileIfThere(out_path);
  r.err = ReadFileIfThere(err_path);
  return r;
}

std::string FreshDir(const std::string& name) {
  // In the build tree, so that two build trees' tests never share a folder, and
  // per test, so that ctest -j runs the cases of one suite side by side safely.
  std::string dir = BinaryDir() + "/test-tmp/" + name;
  if (const auto* test = ::testing::UnitTest::GetInstance()->current_test_info()) {
    dir += std::string("/") + test->test_suite_name() + "." + test->name();
  }
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

}  // namespace lagr::test_support
