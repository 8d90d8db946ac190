#include "tools/lagr/command_registry.h"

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

}  // namespace lagr::tools
