#include "tests/sweep/experiment_file_helpers.h"

#include <fstream>

#include "tests/support/program_run.h"
#include "tools/common/config_error.h"
#include "tools/sweep/experiment.h"

namespace lagr::tools {

std::string WriteTestFile(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string path = dir + "/" + name;
  std::ofstream(path) << text;
  return path;
}

std::string ExperimentErrorOf(const std::string& text, const std::vector<std::string>& mode_names,
                              const std::vector<std::string>& feature_names,
                              const std::vector<std::string>& exposure_modes) {
  const std::string dir = lagr::test_support::FreshDir("experiment_error");
  const std::string path = WriteTestFile(dir, "x.yaml", text);
  try {
    LoadExperiment(path, mode_names, feature_names, exposure_modes);
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    return what.rfind(path, 0) == 0 ? "x.yaml" + what.substr(path.size()) : what;
  }
  return "";
}

}  // namespace lagr::tools
