// Fuzz target: the experiment file of `lagr sweep` (tools/sweep/experiment.h),
// read as the program reads it (the mode names are the onboard presets, the
// eval feature settings and camera exposure modes the program's), then
// expanded into its cells. Worlds named in it are looked up in the data folder
// or beside the file, as for a real sweep. Seeds: experiments/ and
// tests/fuzz/corpus/experiment/ (docs/fuzzing.md).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

#include <fmt/format.h>

#include "sim/render/auto_exposure.h"
#include "tests/fuzz/fuzz_contract.h"
#include "tools/common/atomic_file.h"
#include "tools/eval/evaluation.h"
#include "tools/sweep/experiment.h"
#include "tools/sweep/sweep_cell.h"
#include "vehicle/onboard/learning_components.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string path =
      fmt::format("{}/lagr_fuzz_experiment_{}.yaml", std::filesystem::temp_directory_path().string(), getpid());
  static const std::vector<std::string> modes = lagr::onboard::OnboardPresetNames();
  static const std::vector<std::string> features = lagr::tools::FeatureSettingNames();
  static const std::vector<std::string> exposures = lagr::sim::ExposureModeNames();
  lagr::WriteFileAtomically(path, std::string_view(reinterpret_cast<const char*>(data), size));
  lagr::fuzz::ExpectOnlyConfigErrors("LoadExperiment", [&] {
    const lagr::tools::Experiment x = lagr::tools::LoadExperiment(path, modes, features, exposures);
    (void)lagr::tools::ExpandCells(x);
  });
  return 0;
}
