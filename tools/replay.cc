#include "tools/replay.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <string_view>
#include <type_traits>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>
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

// Log metadata is text: a corrupt or hand-edited log must fail with the file,
// the key and the value, never with std::stoi's bare "stoi". One parser for
// every number the replay reads back (one value or a comma list of them).
template <typename T>
T MetadataNumber(const std::string& path, const std::string& key, const std::string& value, std::string_view item) {
  const std::string where = item == std::string_view(value)
                                ? fmt::format("{}: metadata {} ('{}')", path, key, value)
                                : fmt::format("{}: metadata {} ('{}'): '{}'", path, key, value, item);
  T x{};
  if constexpr (std::is_floating_point_v<T>) {
    // strtod, not from_chars: the writer stores doubles as hex floats ("0x1.8p+0").
    const std::string text(item);
    char* end = nullptr;
    x = std::strtod(text.c_str(), &end);
    if (text.empty() || std::isspace(static_cast<unsigned char>(text[0])) || end != text.c_str() + text.size()) {
      throw ConfigError(fmt::format("{} is not a number", where));
    }
    if (!std::isfinite(x)) throw ConfigError(fmt::format("{} is not a finite number", where));
  } else {
    const auto [end, ec] = std::from_chars(item.data(), item.data() + item.size(), x);
    if (item.empty() || ec != std::errc() || end != item.data() + item.size()) {
      throw ConfigError(fmt::format("{} is not a whole number in [{}, {}]", where, std::numeric_limits<T>::min(),
                                    std::numeric_limits<T>::max()));
    }
  }
  return x;
}

template <typename T>
T MetadataNumber(const std::string& path, const std::string& key, const std::string& value) {
  return MetadataNumber<T>(path, key, value, value);
}

// A comma-separated list of numbers ("" is the empty list; an empty item is an error).
template <typename T>
std::vector<T> MetadataNumberList(const std::string& path, const std::string& key, const std::string& value) {
  std::vector<T> list;
  if (value.empty()) return list;
  std::size_t pos = 0;
  while (true) {
    const std::size_t comma = value.find(',', pos);
    list.push_back(MetadataNumber<T>(path, key, value,
                                     std::string_view(value).substr(pos, comma == std::string::npos ? std::string::npos
                                                                                                      : comma - pos)));
    if (comma == std::string::npos) break;
    pos = comma + 1;
  }
  return list;
}

// A value that must be one of `allowed` (the writer stores enums by name).
std::string MetadataChoice(const std::string& path, const std::string& key, const std::string& value,
                           const std::vector<std::string>& allowed) {
  if (std::find(allowed.begin(), allowed.end(), value) == allowed.end()) {
    throw ConfigError(fmt::format("{}: metadata {} ('{}') is not one of {}", path, key, value, fmt::join(allowed, ", ")));
  }
  return value;
}

// start_pose: 12 hex-float numbers, the 3x4 upper part of X_WV row by row (exact).
Eigen::Isometry3d ParseStartPose(const std::string& path, const std::string& value) {
  const std::vector<double> m = MetadataNumberList<double>(path, "start_pose", value);
  if (m.size() != 12) {
    throw ConfigError(fmt::format("{}: metadata start_pose ('{}') has {} numbers, expected 12 (3x4 X_WV row by row)",
                                  path, value, m.size()));
  }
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
  const std::string& path = options.log_path;
  // The course-wide metadata is checked before the world and configuration are loaded.
  const OnboardMode mode =
      ParseOnboardMode(MetadataChoice(path, "mode", Require(log, path, "mode"), {"learn", "geometry", "oracle"}));
  if (mode == OnboardMode::kOracle) {
    throw ConfigError(fmt::format("{}: an oracle run plans on the true map and cannot be replayed onboard", path));
  }
  const uint64_t seed = MetadataNumber<uint64_t>(path, "seed", Require(log, path, "seed"));
  const std::string stereo_mode =
      MetadataChoice(path, "stereo_mode", Require(log, path, "stereo_mode"), {"sgbm", "ideal"});
  const std::vector<int> no_stereo = MetadataNumberList<int>(path, "no_stereo_runs", Require(log, path, "no_stereo_runs"));
  const Eigen::Isometry3d X_WV_start = ParseStartPose(path, Require(log, path, "start_pose"));
  // The world file gives only what the robot is told: start, goal, bounds.
  const sim::World world = sim::LoadWorld(Require(log, path, "world_path"));
  OnboardConfig config =
      OnboardConfig::Load(WriteConfig(out_dir, "lagr.yaml", Require(log, path, "vehicle_yaml")),
                          WriteConfig(out_dir, "planner.yaml", Require(log, path, "planner_yaml")));
  config.stereo.mode = stereo_mode == "ideal" ? perception::StereoMode::kIdeal : perception::StereoMode::kSgbm;
  const CourseTask task = CourseTaskFromWorld(world, X_WV_start, seed);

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
      const std::string t0_key = fmt::format("run_{}_start_t_s", run);
      const double t0_s = MetadataNumber<double>(path, t0_key, Require(log, path, t0_key));
      const bool stereo_on = std::find(no_stereo.begin(), no_stereo.end(), run) == no_stereo.end();
      stack->BeginRun(run, t0_s, stereo_on);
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
