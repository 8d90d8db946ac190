#include "tools/replay.h"

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <optional>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "planner/memory_file.h"
#include "sim/world_loader.h"
#include "tools/course_task_from_world.h"
#include "tools/onboard_stack.h"
#include "tools/robot_log.h"
#include "vehicle/interface/atomic_file.h"
#include "vehicle/interface/config_error.h"

namespace lagr::tools {
namespace {

std::string Require(const RobotLogReader& log, const std::string& path, const std::string& key) {
  auto v = log.metadata(key);
  if (!v) throw ConfigError(fmt::format("{}: log metadata has no '{}'", path, key));
  return *v;
}

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }

// The configuration files as the live run had them, written beside the replay output.
std::string WriteConfig(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string path = dir + "/" + name;
  WriteFileAtomically(path, std::string_view(text));
  return path;
}

// 12 hex-float numbers, the 3x4 upper part of X_WV row by row (exact).
Eigen::Isometry3d ParsePose(const std::string& text, const std::string& path) {
  std::vector<double> m;
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t comma = text.find(',', pos);
    m.push_back(std::strtod(text.substr(pos, comma - pos).c_str(), nullptr));
    pos = comma == std::string::npos ? text.size() : comma + 1;
  }
  if (m.size() != 12) throw ConfigError(fmt::format("{}: corrupt start_pose in the log metadata", path));
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) X.matrix()(r, c) = m[r * 4 + c];
  return X;
}

}  // namespace

ReplayReport ReplayLog(const ReplayOptions& options) {
  RobotLogReader log(options.log_path);
  const std::string out_dir = options.out_dir.empty()
                                  ? std::filesystem::path(options.log_path).parent_path().string() + "/replay"
                                  : options.out_dir;
  std::filesystem::create_directories(out_dir);
  const OnboardMode mode = ParseOnboardMode(Require(log, options.log_path, "mode"));
  if (mode == OnboardMode::kOracle) {
    throw ConfigError(fmt::format("{}: an oracle run plans on the true map and cannot be replayed onboard",
                                  options.log_path));
  }
  // The world file gives only what the robot is told: start, goal, bounds.
  const sim::World world = sim::LoadWorld(Require(log, options.log_path, "world_path"));
  const uint64_t seed = std::stoull(Require(log, options.log_path, "seed"));
  OnboardConfig config = OnboardConfig::Load(
      WriteConfig(out_dir, "lagr.yaml", Require(log, options.log_path, "vehicle_yaml")),
      WriteConfig(out_dir, "planner.yaml", Require(log, options.log_path, "planner_yaml")));
  config.stereo.mode = Require(log, options.log_path, "stereo_mode") == "ideal" ? perception::StereoMode::kIdeal
                                                                                : perception::StereoMode::kSgbm;
  std::vector<int> no_stereo;
  {
    const std::string list = Require(log, options.log_path, "no_stereo_runs");
    std::size_t pos = 0;
    while (pos < list.size()) {
      const std::size_t comma = list.find(',', pos);
      no_stereo.push_back(std::stoi(list.substr(pos, comma - pos)));
      pos = comma == std::string::npos ? list.size() : comma + 1;
    }
  }

  const CourseTask task =
      CourseTaskFromWorld(world, ParsePose(Require(log, options.log_path, "start_pose"), options.log_path), seed);

  ReplayReport report;
  report.live_digest = log.metadata("learner_output_digest").value_or("");
  std::optional<std::vector<StereoFrame>> frames;
  std::unique_ptr<OnboardStack> stack;
  int run = 0;
  std::optional<WheelCommand> last_command;
  while (auto msg = log.Next()) {
    ++report.messages;
    if (msg->run != run) {
      if (stack) stack->EndRun();
      run = msg->run;
      ++report.runs;
      if (!stack) {
        stack = std::make_unique<OnboardStack>(config, task, mode);
        if (!options.memory_path.empty()) {
          stack->LoadMemory(planner::LoadMemoryFile(options.memory_path, config.planner.world_model));
        }
      }
      const std::string t0 = Require(log, options.log_path, fmt::format("run_{}_start_t_s", run));
      const bool stereo_on = std::find(no_stereo.begin(), no_stereo.end(), run) == no_stereo.end();
      stack->BeginRun(run, std::strtod(t0.c_str(), nullptr), stereo_on);
    }
    std::visit(
        [&](const auto& m) {
          using T = std::decay_t<decltype(m)>;
          if constexpr (std::is_same_v<T, StereoFrame>) {
            if (!frames) frames.emplace();
            frames->push_back(m);
            if (frames->size() == 2) {
              stack->OnStereoFrames(*frames);
              ++report.frames;
              frames.reset();
            }
          } else if constexpr (std::is_same_v<T, GpsFix>) {
            stack->OnGps(m);
          } else if constexpr (std::is_same_v<T, ImuSample>) {
            stack->OnImu(m);
          } else if constexpr (std::is_same_v<T, WheelEncoders>) {
            stack->OnEncoders(m);
          } else if constexpr (std::is_same_v<T, IrRanges>) {
            stack->OnIr(m);
          } else if constexpr (std::is_same_v<T, BumperState>) {
            stack->OnBumper(m);
          } else if constexpr (std::is_same_v<T, MotorState>) {
            stack->OnMotor(m);
          } else if constexpr (std::is_same_v<T, WheelCommand>) {
            const planner::NavigatorOutput out = stack->StepNavigator(m.t_s);
            ++report.commands_compared;
            if (!SameBits(out.command.left_mps, m.left_mps) || !SameBits(out.command.right_mps, m.right_mps)) {
              ++report.command_mismatches;
            }
          } else if constexpr (std::is_same_v<T, PoseEstimate>) {
            const PoseEstimate e = stack->pose_estimate();
            ++report.poses_compared;
            if (!(e.X_WV.matrix() == m.X_WV.matrix())) ++report.pose_mismatches;
          }
        },
        msg->payload);
  }
  if (stack) stack->EndRun();
  if (stack) {
    report.digest = fmt::format("{:016x}", stack->output_digest());
    planner::SaveMemoryFile(out_dir + "/memory.lagrmem", stack->SaveMemory());
  }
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
