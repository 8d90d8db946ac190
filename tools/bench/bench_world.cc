// `lagr bench world --out FILE.json`: loading and building a world at the
// limits of docs/worlds.md ("Limits"): a polygon of the largest allowed size
// (sim::WorldLimits::kPolygonPoints points, a wavy circle 80 m across, every
// coordinate written with all its digits) in a 100 m world, once as an
// impassable vegetation patch and once as a ground region. Reported per case,
// medians over the repetitions: the file's size, LoadWorldFromString (YAML
// parsing plus validation, the polygon checks included), Heightfield::Build
// and TrueMap::Build (which `lagr check` adds), and BuildVegetation (the
// renderer's grass and cores; 50 blades a square metre here).
#include <chrono>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "sim/render/render_scene.h"
#include "sim/truth/ground_truth.h"
#include "sim/world/heightfield.h"
#include "sim/world/world_loader.h"
#include "tools/bench/bench_registry.h"

namespace lagr::tools {
namespace {

std::string LargestPolygonYaml() {
  const int n = sim::WorldLimits::kPolygonPoints;
  std::string points;
  for (int k = 0; k < n; ++k) {
    const double a = 2.0 * std::numbers::pi * k / n;
    const double r = 40.0 * (1.0 + 0.08 * std::sin(37.0 * a));
    points += fmt::format("{}[{}, {}]", k == 0 ? "" : ", ", r * std::cos(a), r * std::sin(a));
  }
  return "[" + points + "]";
}

double MsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

nlohmann::json RunWorldBench(const BenchOptions& options) {
  const int repetitions = options.repetitions > 0 ? options.repetitions : options.quick ? 1 : 5;
  const std::string polygon = LargestPolygonYaml();
  const std::string terrain = "terrain: {min: [-50, -50], max: [50, 50], resolution_m: 0.2}\n";
  const std::string course = "course: {start: [-47, -47], goal: [47, -47]}\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"vegetation", terrain + "vegetation:\n  - {name: brush, passable: false, density_per_m2: 50, polygon: " +
                         polygon + "}\n" + course},
      {"region", "terrain:\n  min: [-50, -50]\n  max: [50, 50]\n  regions:\n    - {material: road, polygon: " +
                     polygon + "}\n" + course},
  };
  nlohmann::json out = {{"polygon_points", sim::WorldLimits::kPolygonPoints}, {"repetitions", repetitions}};
  for (const auto& [name, yaml] : cases) {
    std::vector<double> load_ms, heightfield_ms, true_map_ms, vegetation_ms;
    for (int r = 0; r < repetitions; ++r) {
      auto t0 = std::chrono::steady_clock::now();
      const sim::World world = sim::LoadWorldFromString(yaml, name + ".yaml");
      load_ms.push_back(MsSince(t0));
      t0 = std::chrono::steady_clock::now();
      const sim::Heightfield hf = sim::Heightfield::Build(world);
      heightfield_ms.push_back(MsSince(t0));
      t0 = std::chrono::steady_clock::now();
      const sim::TrueMap truth = sim::TrueMap::Build(world, hf);
      true_map_ms.push_back(MsSince(t0));
      t0 = std::chrono::steady_clock::now();
      const sim::VegetationScene scene = sim::BuildVegetation(world, hf, 4.0, 3'000'000);
      vegetation_ms.push_back(MsSince(t0));
    }
    out[name] = {{"file_bytes", yaml.size()},
                 {"load_ms_median", Median(load_ms)},
                 {"heightfield_ms_median", Median(heightfield_ms)},
                 {"true_map_ms_median", Median(true_map_ms)},
                 {"vegetation_scene_ms_median", Median(vegetation_ms)},
                 {"load_ms_all", load_ms}};
  }
  return out;
}

const bool kRegistered = RegisterBench(
    {"world", "Loading and building a world with a polygon of the largest allowed size", &RunWorldBench});

}  // namespace
}  // namespace lagr::tools
