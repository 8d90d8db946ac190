// `lagr bench physics`: physics plus the non-camera sensors on worlds/field.yaml
// (no pose filter, no logging): a SimulatedRobot driven by a fixed command
// pattern (straight, turns, into the grass) for a fixed simulated time,
// repeated; reports the median real-time factor (simulated s per wall s) and
// the median wall time per physics step.
#include <chrono>
#include <cmath>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "sim/world/heightfield.h"
#include "sim/world/world_loader.h"
#include "tools/bench/bench_registry.h"
#include "tools/lagr/command_registry.h"
#include "vehicle/model/sensor_config.h"
#include "vehicle/model/simulated_robot.h"
#include "vehicle/model/vehicle_config.h"
#include "tools/common/data_dir.h"

namespace lagr::tools {
namespace {

// A repeatable pattern: straight, gentle turns both ways, a spin in place.
WheelCommand PatternAt(double t_s) {
  const double phase = std::fmod(t_s, 20.0);
  if (phase < 8.0) return {t_s, 1.2, 1.2};
  if (phase < 11.0) return {t_s, 1.2, 0.8};
  if (phase < 14.0) return {t_s, 0.8, 1.2};
  if (phase < 16.0) return {t_s, -0.6, 0.6};
  return {t_s, 1.0, 1.0};
}

nlohmann::json RunPhysicsBench(const BenchOptions& options) {
  const std::string world_path = sim::ResolveWorldPath("field");
  const sim::World world = sim::LoadWorld(world_path);
  const sim::Heightfield heightfield = sim::Heightfield::Build(world);
  const std::string yaml = DataPath("vehicle/lagr.yaml");
  const vehicle::VehicleConfig vehicle_config = vehicle::VehicleConfig::LoadFile(yaml);
  const vehicle::SensorConfig sensor_config = vehicle::SensorConfig::LoadFile(yaml);
  const int repetitions = options.repetitions > 0 ? options.repetitions : (options.quick ? 1 : 5);
  const double sim_seconds = options.quick ? 2.0 : 30.0;

  std::vector<double> factors, step_us;
  int64_t readings = 0;
  for (int rep = 0; rep < repetitions; ++rep) {
    vehicle::SimulatedRobot robot(world, heightfield, vehicle_config, sensor_config, world.course.seed);
    const auto steps = static_cast<int64_t>(sim_seconds / robot.step_s());
    const auto t0 = std::chrono::steady_clock::now();
    for (int64_t i = 0; i < steps; ++i) {
      const vehicle::RobotStepResult r = robot.Step(PatternAt(robot.time_s()));
      if (!r.ok) throw std::runtime_error("bench physics: " + r.error);
      readings += r.has_reading() ? 1 : 0;
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    factors.push_back(robot.time_s() / wall);
    step_us.push_back(wall / static_cast<double>(steps) * 1e6);
  }
  return {{"world", world_path},
          {"step_s", 1.0 / 240.0},
          {"simulated_s_per_repetition", sim_seconds},
          {"repetitions", repetitions},
          {"realtime_factor", Median(factors)},
          {"realtime_factor_all", factors},
          {"step_wall_us_median", Median(step_us)},
          {"steps_with_readings", readings}};
}

const bool kRegistered = RegisterBench(
    {"physics", "Physics plus the non-camera sensors on worlds/field.yaml (real-time factor)", &RunPhysicsBench});

}  // namespace
}  // namespace lagr::tools
