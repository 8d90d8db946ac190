// lagr: the command-line front end. Subcommands register themselves
// (tools/lagr/command_registry.h); `lagr --help` lists them.
#include <cstdio>
#include <exception>
#include <map>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "tools/common/build_info.h"
#include "tools/lagr/command_registry.h"
#include "tools/common/config_error.h"

int main(int argc, char** argv) {
  CLI::App app{"lagr: a physics-simulated LAGR robot testbed with the learner in the loop"};
  app.set_version_flag("--version", fmt::format("lagr {} (commit {})", lagr::BuildVersion(), lagr::BuildCommit()),
                       "Print the version and the commit lagr was built from");
  app.require_subcommand(1);
  std::map<CLI::App*, lagr::tools::CommandRun> runs;
  for (const auto& spec : lagr::tools::RegisteredCommands()) {
    CLI::App* sub = app.add_subcommand(spec.name, spec.help);
    runs[sub] = spec.set_up(*sub);
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version exit 0; a usage error is bad input, like a bad
    // file, so it exits 2 (CLI11's own codes start at 100).
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    for (auto& [sub, run] : runs) {
      if (sub->parsed()) return run();
    }
  } catch (const lagr::ConfigError& e) {
    std::fprintf(stderr, "lagr: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "lagr: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
