#include "tools/replay/replay.h"

#include <cstring>
#include <filesystem>
#include <memory>
#include <optional>
#include <string_view>
#include <type_traits>
#include <variant>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "planner/world_model/memory_file.h"
#include "tools/common/atomic_file.h"
#include "tools/common/config_error.h"
#include "tools/log/robot_log.h"
#include "vehicle/onboard/onboard_stack.h"

namespace lagr::tools {
namespace {

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }

// The configuration files as the live run had them, written beside the replay output.
std::string WriteConfig(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string path = dir + "/" + name;
  WriteFileAtomically(path, std::string_view(text));
  return path;
}

// The mode and the components the live run had in force. A log without
// "components" (written before they were switches) ran its preset's.
onboard::OnboardMode ReadMode(const RobotLogReader& log) {
  std::vector<std::string> names = onboard::OnboardPresetNames();
  names.push_back("custom");
  const std::string name = log.MetadataChoice("mode", names);
  const onboard::OnboardPreset* preset = onboard::FindOnboardPreset(name);
  const std::optional<std::string> text = log.metadata("components");
  if (!text) {
    if (!preset) throw ConfigError(fmt::format("{}: metadata mode custom needs metadata components", log.path()));
    return onboard::ParseOnboardMode(name);
  }
  onboard::LearningComponents components;
  try {
    components = onboard::LearningComponents::Parse(*text);
  } catch (const ConfigError& e) {
    throw ConfigError(fmt::format("{}: metadata {}", log.path(), e.what()));
  }
  onboard::OnboardMode mode = onboard::OnboardMode::WithComponents(components);
  if (preset && preset->oracle) mode = onboard::ParseOnboardMode(name);
  if (mode.name != name)
    throw ConfigError(fmt::format("{}: metadata components ('{}') do not match metadata mode ('{}'): they are mode {}'s",
                                  log.path(), *text, name, mode.name));
  return mode;
}

}  // namespace

ReplayReport ReplayLog(const ReplayOptions& options) {
  RobotLogReader log(options.log_path);
  const std::string out_dir = options.out_dir.empty()
                                  ? std::filesystem::path(options.log_path).parent_path().string() + "/replay"
                                  : options.out_dir;
  // What the robot was told and how it was configured, all from the log: the
  // metadata is checked before anything is built.
  const onboard::OnboardMode mode = ReadMode(log);
  if (mode.oracle) {
    throw ConfigError(fmt::format("{}: an oracle run plans on the true map and cannot be replayed onboard", log.path()));
  }
  const std::string stereo_mode = log.MetadataChoice("stereo_mode", {"sgbm", "ideal"});
  const CourseTask task = log.ReadCourseTask();
  CreateOutputDirectory(out_dir);
  onboard::OnboardConfig config =
      onboard::OnboardConfig::Load(WriteConfig(out_dir, "lagr.yaml", log.RequireMetadata("vehicle_yaml")),
                                   WriteConfig(out_dir, "planner.yaml", log.RequireMetadata("planner_yaml")));
  config.stereo.mode = stereo_mode == "ideal" ? perception::StereoMode::kIdeal : perception::StereoMode::kSgbm;

  onboard::OnboardStack stack(config, task, mode);
  if (!options.memory_path.empty()) {
    try {
      stack.LoadMemory(planner::LoadMemoryFile(options.memory_path, config.planner.world_model));
    } catch (...) {
      RethrowNamingFile(options.memory_path);
    }
  }
  // A run started from --models is replayed from the same models, or not at all.
  const std::optional<std::string> models_digest = log.metadata("models_digest");
  if (!options.models_path.empty()) {
    if (!models_digest)
      throw ConfigError(fmt::format("--models {}: the live run of {} started from no models", options.models_path,
                                    log.path()));
    stack.LoadModels(planner::LoadMemoryFile(options.models_path, config.planner.world_model), options.models_path);
    const std::string digest = fmt::format("{:016x}", stack.LearnerStateDigest());
    if (digest != *models_digest)
      throw ConfigError(fmt::format("--models {}: its models (digest {}) are not those the live run of {} started "
                                    "from (metadata models_digest {})",
                                    options.models_path, digest, log.path(), *models_digest));
  } else if (models_digest) {
    throw ConfigError(fmt::format("{}: the live run started from learner models (metadata models_digest {}); "
                                  "pass the same file with --models",
                                  log.path(), *models_digest));
  }
  ReplayReport report;
  // A log whose course was killed has completed_runs but no final digest:
  // replay the runs that completed (up to the last committed run end) and
  // check those against the digest committed with it.
  report.log_complete = log.metadata("learner_output_digest").has_value() || !log.metadata("completed_runs");
  int last_run = 0;
  if (report.log_complete) {
    report.live_digest = log.metadata("learner_output_digest").value_or("");
  } else {
    last_run = static_cast<int>(log.MetadataUint64("completed_runs"));
    if (last_run == 0)
      throw ConfigError(fmt::format("{}: an unfinished log (its course stopped before run 1 ended): no run to check",
                                    log.path()));
    report.live_digest = log.RequireMetadata("completed_output_digest");
  }
  // The stack's output at the last control tick, compared with the outputs the
  // live run logged after it.
  std::optional<planner::NavigatorOutput> last_output;
  while (auto msg = log.Next()) {
    ++report.messages;
    if (const auto* input = std::get_if<RobotInput>(&msg->payload)) {
      if (std::holds_alternative<RunStart>(*input)) ++report.runs;
      if (std::holds_alternative<CameraTick>(*input)) ++report.frames;
      if (auto out = stack.Receive(*input)) last_output = std::move(out);
      if (const auto* end = std::get_if<RunEnd>(input); end && end->run == last_run) break;
      continue;
    }
    const RobotOutput& logged = std::get<RobotOutput>(msg->payload);
    if (const auto* command = std::get_if<WheelCommand>(&logged)) {
      ++report.commands_compared;
      if (!last_output || !SameBits(last_output->command.left_mps, command->left_mps) ||
          !SameBits(last_output->command.right_mps, command->right_mps)) {
        ++report.command_mismatches;
      }
    } else if (const auto* pose = std::get_if<PoseEstimate>(&logged)) {
      ++report.poses_compared;
      if (!(stack.pose_estimate().X_WV.matrix() == pose->X_WV.matrix())) ++report.pose_mismatches;
    }
  }
  report.digest = fmt::format("{:016x}", stack.output_digest());
  planner::SaveMemoryFile(out_dir + "/memory.lagrmem", stack.SaveMemory());
  const nlohmann::json j = {{"log", options.log_path},
                            {"mode", mode.name},
                            {"components", mode.components.ToString()},
                            {"messages", report.messages},
                            {"runs", report.runs},
                            {"log_complete", report.log_complete},
                            {"frames", report.frames},
                            {"commands_compared", report.commands_compared},
                            {"command_mismatches", report.command_mismatches},
                            {"poses_compared", report.poses_compared},
                            {"pose_mismatches", report.pose_mismatches},
                            {"output_digest", report.digest},
                            {"live_output_digest", report.live_digest},
                            {"identical", report.identical()}};
  WriteFileAtomically(out_dir + "/replay.json", std::string_view(j.dump(2) + "\n"));
  return report;
}

}  // namespace lagr::tools
