// Fuzz target: the loaders of vehicle/lagr.yaml and planner/planner.yaml, all
// of them on the same bytes, as files (they take paths): the vehicle model's
// (body, drive, sensors, camera rig) and the onboard software's
// (OnboardConfig::Load: pose filter, perception, stereo, planner), and the
// sensor-fault file of `lagr course --faults`. Each reads
// only its own sections, so one input can be either file or both at once.
// Seeds: vehicle/lagr.yaml, planner/planner.yaml and tests/fuzz/corpus/config/
// (docs/fuzzing.md).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

#include <fmt/format.h>

#include "tests/fuzz/fuzz_contract.h"
#include "tools/common/atomic_file.h"
#include "vehicle/model/camera_rig_config.h"
#include "vehicle/model/fault_schedule.h"
#include "vehicle/model/sensor_config.h"
#include "vehicle/model/vehicle_config.h"
#include "vehicle/onboard/onboard_stack.h"

namespace {

const std::string& InputPath() {
  static const std::string path =
      fmt::format("{}/lagr_fuzz_config_{}.yaml", std::filesystem::temp_directory_path().string(), getpid());
  return path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using lagr::fuzz::ExpectOnlyConfigErrors;
  const std::string& path = InputPath();
  lagr::WriteFileAtomically(path, std::string_view(reinterpret_cast<const char*>(data), size));
  ExpectOnlyConfigErrors("VehicleConfig", [&] { (void)lagr::vehicle::VehicleConfig::LoadFile(path); });
  ExpectOnlyConfigErrors("SensorConfig", [&] { (void)lagr::vehicle::SensorConfig::LoadFile(path); });
  ExpectOnlyConfigErrors("CameraRigConfig", [&] { (void)lagr::vehicle::CameraRigConfig::LoadFile(path); });
  ExpectOnlyConfigErrors("OnboardConfig", [&] { (void)lagr::onboard::OnboardConfig::Load(path, path); });
  ExpectOnlyConfigErrors("FaultSchedule", [&] { (void)lagr::vehicle::FaultSchedule::LoadFile(path); });
  return 0;
}
