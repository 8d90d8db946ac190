// `lagr replay LOG [--out DIR] [--memory FILE] [--models FILE]`: runs the onboard software on a
// recorded course without the simulator (tools/replay/replay.h) and says whether it
// reproduced the live run exactly. Exit 0 when identical, 3 when not.
#include <fmt/format.h>

#include "tools/common/exit_status.h"
#include "tools/lagr/command_registry.h"
#include "tools/replay/replay.h"

namespace lagr::tools {
namespace {

CommandRun SetUpReplay(CLI::App& app) {
  auto options = std::make_shared<ReplayOptions>();
  app.add_option("log", options->log_path, "A robot log written by lagr course --record")->required();
  app.add_option("--out", options->out_dir, "Output folder (default: LOG's folder/replay)");
  app.add_option("--memory", options->memory_path, "Start from this memory file (if the live run did)");
  app.add_option("--models", options->models_path,
                 "Start from this memory file's learner models (if the live run did, with lagr course --models)");
  return [options]() {
    const ReplayReport r = ReplayLog(*options);
    fmt::print("replayed {} messages: {} runs, {} camera ticks, {} commands ({} differ), {} pose estimates ({} differ)\n",
               r.messages, r.runs, r.frames, r.commands_compared, r.command_mismatches, r.poses_compared,
               r.pose_mismatches);
    if (!r.log_complete) fmt::print("an unfinished log (its course was stopped): replayed its {} completed runs\n", r.runs);
    fmt::print("output digest {} (live run: {}): {}\n", r.digest, r.live_digest,
               r.identical() ? "identical to the live run" : "DIFFERS from the live run");
    return r.identical() ? kExitOk : kExitCheckFailed;
  };
}

const bool kRegistered = RegisterCommand(
    {"replay", "Run the onboard software on a recorded log, without the simulator, and compare", &SetUpReplay});

}  // namespace
}  // namespace lagr::tools
