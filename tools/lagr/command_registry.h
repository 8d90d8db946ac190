// CommandRegistry: each `lagr` subcommand lives in its own cmd_*.cc file and
// registers itself here at static-initialization time, so adding a subcommand
// never touches main.cc.
//
//   static const bool kRegistered = lagr::tools::RegisterCommand(
//       {"drive", "Play timed wheel commands ...", &SetUpDrive});
//
// SetUp adds the subcommand's options to `app` (a CLI11 subcommand) and returns
// the function to run once parsing succeeded. Run returns the exit status.
// A ConfigError escaping Run is printed as "lagr: <message>" with exit status 2.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace lagr::tools {

using CommandRun = std::function<int()>;

struct CommandSpec {
  std::string name;
  std::string help;
  std::function<CommandRun(CLI::App& app)> set_up;
};

bool RegisterCommand(CommandSpec spec);
const std::vector<CommandSpec>& RegisteredCommands();

}  // namespace lagr::tools
