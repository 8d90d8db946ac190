#include "tests/tools/lagr_program_helpers.h"

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>

#include "tools/common/atomic_file.h"

namespace lagr::tools::testing {

namespace fs = std::filesystem;

ProgramRun RunLagr(const std::string& args, const std::string& dir) {
  fs::create_directories(dir);
  const std::string out_path = dir + "/stdout.txt";
  const std::string err_path = dir + "/stderr.txt";
  const std::string command = std::string("cd '") + LAGR_SOURCE_DIR + "' && '" + LAGR_BINARY_DIR + "/bin/lagr' " +
                              args + " >'" + out_path + "' 2>'" + err_path + "'";
  const int raw = std::system(command.c_str());
  ProgramRun r;
  r.exit_status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = fs::exists(out_path) ? ReadFileToString(out_path) : "";
  r.err = fs::exists(err_path) ? ReadFileToString(err_path) : "";
  return r;
}

std::string FreshDir(const std::string& suite, const std::string& name) {
  const std::string dir = ::testing::TempDir() + "/" + suite + "/" + name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

}  // namespace lagr::tools::testing
