// Experiment files written by tests: a file in a folder, and the error an
// experiment file's text gives (its path shortened to x.yaml), for the
// decoding tests of both tasks.
#pragma once

#include <string>
#include <vector>

namespace lagr::tools {

// Writes `text` to DIR/NAME; returns the path.
std::string WriteTestFile(const std::string& dir, const std::string& name, const std::string& text);

// The ConfigError message of LoadExperiment on `text` written as x.yaml, the
// path shortened to "x.yaml"; "" when it decodes.
std::string ExperimentErrorOf(const std::string& text, const std::vector<std::string>& mode_names = {},
                              const std::vector<std::string>& feature_names = {},
                              const std::vector<std::string>& exposure_modes = {});

}  // namespace lagr::tools
