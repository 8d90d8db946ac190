#include "tools/common/data_dir.h"

#include <cstdlib>
#include <filesystem>
#include <system_error>

#include <fmt/format.h>

#include "tools/common/config_error.h"

namespace lagr {
namespace {

namespace fs = std::filesystem;

// A data folder holds at least the default configuration files.
bool IsDataDir(const fs::path& dir) {
  std::error_code ec;
  return fs::is_regular_file(dir / "vehicle" / "lagr.yaml", ec) && fs::is_regular_file(dir / "planner" / "planner.yaml", ec);
}

}  // namespace

std::string DataDir() {
  if (const char* env = std::getenv("LAGR_DATA_DIR"); env != nullptr && *env != '\0') {
    if (!IsDataDir(env)) {
      throw ConfigError(fmt::format("LAGR_DATA_DIR={}: not a lagr data folder (no vehicle/lagr.yaml and planner/planner.yaml)", env));
    }
    return env;
  }
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  const fs::path candidate = exe.parent_path().parent_path() / "share" / "lagr";
  if (ec || !IsDataDir(candidate)) {
    throw ConfigError(fmt::format("cannot find lagr's data folder: {} holds no vehicle/lagr.yaml and "
                                  "planner/planner.yaml (install lagr, or set LAGR_DATA_DIR)",
                                  candidate.string()));
  }
  return candidate.string();
}

std::string DataPath(std::string_view relative) { return (fs::path(DataDir()) / relative).string(); }

}  // namespace lagr
