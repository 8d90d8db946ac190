// lagr: the command-line front end. Subcommands register themselves
// (tools/lagr/command_registry.h); `lagr --help` lists them.
//
// Exit statuses: tools/common/exit_status.h. Every message names the file it
// is about.
#include <cstdio>
#include <exception>
#include <filesystem>
#include <map>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "tools/common/build_info.h"
#include "tools/lagr/command_registry.h"
#include "tools/common/config_error.h"
#include "tools/common/exit_status.h"
#include "tools/common/io_error.h"

int main(int argc, char** argv) {
  CLI::App app{"lagr: a physics-simulated LAGR robot testbed with the learner in the loop"};
  app.set_version_flag("--version", fmt::format("lagr {} (commit {})", lagr::BuildVersion(), lagr::BuildCommit()),
                       "Print the version and the commit lagr was built from");
  app.require_subcommand(1);
  app.footer(
      "Exit status: 0 done; 1 an internal error (a bug); 2 bad input: a world, configuration, memory, log, command\n"
      "or experiment file, or the command line (the message names the file, line and key); 3 a check failed: `lagr\n"
      "replay` did not reproduce the live run, or a sweep's expectation did not hold; 4 a sweep cell failed or is\n"
      "missing; 5 an output could not be written (the message names it).");
  std::map<CLI::App*, lagr::tools::CommandRun> runs;
  for (const auto& spec : lagr::tools::RegisteredCommands()) {
    CLI::App* sub = app.add_subcommand(spec.name, spec.help);
    runs[sub] = spec.set_up(*sub);
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version are "errors" with status 0; a bad command line is bad input.
    return app.exit(e) == 0 ? lagr::kExitOk : lagr::kExitBadInput;
  }
  try {
    for (auto& [sub, run] : runs) {
      if (sub->parsed()) return run();
    }
  } catch (const lagr::ConfigError& e) {
    std::fprintf(stderr, "lagr: %s\n", e.what());
    return lagr::kExitBadInput;
  } catch (const lagr::IoError& e) {
    std::fprintf(stderr, "lagr: %s\n", e.what());
    return lagr::kExitOutputFailed;
  } catch (const std::filesystem::filesystem_error& e) {
    // The paths are in the message ("filesystem error: ...: Permission denied [out/x]").
    std::fprintf(stderr, "lagr: %s\n", e.what());
    return lagr::kExitOutputFailed;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "lagr: error: %s\n", e.what());
    return lagr::kExitInternalError;
  }
  return lagr::kExitOk;
}
