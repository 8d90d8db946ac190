// `lagr drive WORLD --commands CMD.csv --out DIR [--seed N] [--vehicle FILE]`:
// plays timed wheel commands (tools/drive/wheel_command_script.h) on the simulated
// robot with the pose filter in the loop, writes DIR/trajectory.csv (true pose,
// estimated pose and every sensor reading at its rate; tools/drive/trajectory_log.h)
// and prints a summary: distance, final poses, estimate error, bumper hits and
// the real-time factor (the only wall-clock figure; it is not in the file).
#include <chrono>
#include <cmath>
#include <memory>
#include <numbers>

#include <fmt/format.h>

#include "sim/world/heightfield.h"
#include "sim/world/world_loader.h"
#include "tools/lagr/command_registry.h"
#include "tools/common/yaml_map.h"
#include "vehicle/interface/vehicle_file.h"
#include "perception/pose/pose_filter.h"
#include "tools/drive/scripted_drive.h"
#include "vehicle/model/sensor_config.h"
#include "vehicle/model/simulated_robot.h"
#include "vehicle/model/vehicle_config.h"
#include "tools/drive/wheel_command_script.h"
#include "tools/common/data_dir.h"

namespace lagr::tools {
namespace {

struct DriveArgs {
  std::string world;
  std::string commands;
  std::string out;
  std::string vehicle_yaml;
  int64_t seed = -1;
};

double Yaw(const Eigen::Matrix3d& R) { return std::atan2(R(1, 0), R(0, 0)); }
constexpr double kDeg = 180.0 / std::numbers::pi;

int RunDrive(const DriveArgs& args) {
  const std::string world_path = sim::ResolveWorldPath(args.world);
  const sim::World world = sim::LoadWorld(world_path);
  const tools::WheelCommandScript script = tools::WheelCommandScript::LoadFile(args.commands);
  const std::string vehicle_yaml = args.vehicle_yaml.empty() ? DataPath("vehicle/lagr.yaml") : args.vehicle_yaml;
  YamlMap root = VehicleFile().Load(vehicle_yaml);
  const vehicle::VehicleConfig vehicle_config = vehicle::VehicleConfig::FromYaml(root);
  const vehicle::SensorConfig sensor_config = vehicle::SensorConfig::FromYaml(root);
  const perception::PoseFilterOptions filter_options = perception::PoseFilterOptions::FromYaml(root);
  const uint64_t seed = args.seed >= 0 ? static_cast<uint64_t>(args.seed) : world.course.seed;

  const sim::Heightfield heightfield = sim::Heightfield::Build(world);
  vehicle::SimulatedRobot robot(world, heightfield, vehicle_config, sensor_config, seed);
  const auto wall0 = std::chrono::steady_clock::now();
  const tools::ScriptedDriveResult r = tools::RunScriptedDrive(robot, script, filter_options);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  const std::string out_path = args.out + "/trajectory.csv";
  r.log.Write(out_path);

  const Eigen::Vector3d p = r.final_true_X_WV.translation();
  const Eigen::Vector3d e = r.final_estimate.X_WV.translation();
  fmt::print("drive {} on {} (seed {}): {:.2f} s simulated in {} steps, {:.3f} s wall, {:.0f}x real time\n",
             args.commands, world_path, seed, r.sim_time_s, r.steps, wall_s,
             wall_s > 0 ? r.sim_time_s / wall_s : 0.0);
  fmt::print("  distance driven      {:.2f} m\n", r.distance_m);
  fmt::print("  final pose, true     east {:.2f} m, north {:.2f} m, yaw {:.1f} deg\n", p.x(), p.y(),
             Yaw(r.final_true_X_WV.linear()) * kDeg);
  fmt::print("  final pose, estimate east {:.2f} m, north {:.2f} m, yaw {:.1f} deg\n", e.x(), e.y(),
             r.final_estimate.yaw_rad * kDeg);
  fmt::print("  estimate error       final {:.2f} m, max {:.2f} m, rms {:.2f} m\n", r.final_position_error_m,
             r.max_position_error_m, r.rms_position_error_m);
  fmt::print("  bumper hits          {}\n", r.bumper_hits);
  fmt::print("  wrote {} ({} rows)\n", out_path, r.log.row_count());
  if (!r.ok) {
    fmt::print(stderr, "lagr drive: {}\n", r.error);
    return 1;
  }
  return 0;
}

CommandRun SetUpDrive(CLI::App& app) {
  auto args = std::make_shared<DriveArgs>();
  app.add_option("world", args->world, "World file, or a name in worlds/ (e.g. field)")->required();
  app.add_option("--commands", args->commands, "CSV of timed wheel commands: t_s,left_mps,right_mps")->required();
  app.add_option("--out", args->out, "Output folder (gets trajectory.csv)")->required();
  app.add_option("--seed", args->seed, "Noise seed (default: the world's course.seed)");
  app.add_option("--vehicle", args->vehicle_yaml, "Vehicle file (default: vehicle/lagr.yaml)");
  return [args]() { return RunDrive(*args); };
}

const bool kRegistered = RegisterCommand(
    {"drive", "Play timed wheel commands on a world; write the trajectory and every sensor reading",
     &SetUpDrive});

}  // namespace
}  // namespace lagr::tools
