#include "tools/command_registry.h"

#include <algorithm>
#include <cstdlib>

namespace lagr::tools {
namespace {
std::vector<CommandSpec>& Registry() {
  static std::vector<CommandSpec> registry;
  return registry;
}
}  // namespace

bool RegisterCommand(CommandSpec spec) {
  auto& r = Registry();
  r.push_back(std::move(spec));
  std::sort(r.begin(), r.end(), [](const CommandSpec& a, const CommandSpec& b) { return a.name < b.name; });
  return true;
}

const std::vector<CommandSpec>& RegisteredCommands() { return Registry(); }

std::string SourceDir() {
  if (const char* env = std::getenv("LAGR_SOURCE_DIR"); env != nullptr && *env != '\0') return env;
  return LAGR_SOURCE_DIR;
}

}  // namespace lagr::tools
