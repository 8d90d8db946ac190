// Replay: `lagr replay LOG`. Feeds a recorded course (tools/log/robot_log.h) back
// through the onboard software (vehicle/onboard/onboard_stack.h), without the simulator
// or the renderer, in the order the robot received it. Because the onboard
// software is deterministic, the replay rebuilds exactly the live run's
// learner models, world model and classifications; it checks this by
// comparing every command and pose estimate with the logged ones and its
// output digest with the live run's.
#pragma once

#include <cstdint>
#include <string>

namespace lagr::tools {

struct ReplayOptions {
  std::string log_path;
  std::string out_dir;       // replay.json and memory.lagrmem go here (default: beside the log)
  std::string memory_path;   // start from this memory file (when the live run did)
  std::string models_path;   // start from this file's learner models (when the live run did, --models)
};

struct ReplayReport {
  int64_t messages = 0;
  int runs = 0;
  // False for the partial log of a killed course: then only its completed runs
  // were replayed and checked.
  bool log_complete = true;
  int frames = 0;
  int64_t commands_compared = 0;
  int64_t command_mismatches = 0;
  int64_t poses_compared = 0;
  int64_t pose_mismatches = 0;
  std::string digest;       // this replay's output digest
  std::string live_digest;  // the one the live run stored in the log
  bool identical() const {
    return command_mismatches == 0 && pose_mismatches == 0 && !digest.empty() && digest == live_digest;
  }
};

// Throws ConfigError for a bad log (not a log, wrong version, corrupt message).
ReplayReport ReplayLog(const ReplayOptions& options);

}  // namespace lagr::tools
