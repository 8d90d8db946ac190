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

}  // namespace

ReplayReport ReplayLog(const ReplayOptions& options) {
  RobotLogReader log(options.log_path);
  const std::string out_dir = options.out_dir.empty()
                                  ? std::filesystem::path(options.log_path).parent_path().string() + "/replay"
                                  : options.out_dir;
  // What the robot was told and how it was configured, all from the log: the
  // metadata is checked before anything is built.
  const onboard::OnboardMode mode = onboard::ParseOnboardMode(log.MetadataChoice("mode", {"learn", "geometry", "oracle"}));
  if (mode == onboard::OnboardMode::kOracle) {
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
  ReplayReport report;
  report.live_digest = log.metadata("learner_output_digest").value_or("");
  // The stack's output at the last control tick, compared with the outputs the
  // live run logged after it.
  std::optional<planner::NavigatorOutput> last_output;
  while (auto msg = log.Next()) {
    ++report.messages;
    if (const auto* input = std::get_if<RobotInput>(&msg->payload)) {
      if (std::holds_alternative<RunStart>(*input)) ++report.runs;
      if (std::holds_alternative<CameraTick>(*input)) ++report.frames;
      if (auto out = stack.Receive(*input)) last_output = std::move(out);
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
                            {"messages", report.messages},
                            {"runs", report.runs},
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
