// `lagr check [WORLD] [--true-map FILE.png]`: loads and validates a world
// (a path, or a name in worlds/), builds its heightfield and true map, and
// prints what it holds: extent and grid, height range, materials in use with
// their class, vegetation patches with area and passability, obstacles by
// kind, the course (start, goal, straight-line distance, limits) and seed.
// A bad world throws ConfigError, which `lagr` prints and exits 2 on.
#include <cmath>
#include <map>
#include <memory>
#include <numbers>
#include <set>

#include <fmt/format.h>

#include "sim/truth/ground_truth.h"
#include "sim/world/heightfield.h"
#include "sim/world/polygon.h"
#include "sim/world/world_loader.h"
#include "tools/lagr/command_registry.h"

namespace lagr::tools {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

const char* KindName(sim::SolidKind k) {
  switch (k) {
    case sim::SolidKind::kBox: return "box";
    case sim::SolidKind::kFence: return "fence";
    case sim::SolidKind::kWall: return "wall";
    case sim::SolidKind::kBale: return "bale";
    case sim::SolidKind::kTree: return "tree";
    case sim::SolidKind::kRock: return "rock";
  }
  return "?";
}

int RunCheck(const std::string& world_arg, const std::string& true_map_png) {
  const std::string path = sim::ResolveWorldPath(world_arg);
  const sim::World w = sim::LoadWorld(path);
  const sim::Heightfield hf = sim::Heightfield::Build(w);
  const sim::TrueMap truth = sim::TrueMap::Build(w, hf);
  const sim::TerrainSpec& t = w.terrain;

  fmt::print("world {} ({}): OK\n", w.name, path);
  if (!w.description.empty()) fmt::print("  {}\n", w.description);
  fmt::print("terrain: [{:g}, {:g}] x [{:g}, {:g}] m ({:g} m x {:g} m), {} x {} vertices at {:g} m\n", t.min_m.x(),
             t.max_m.x(), t.min_m.y(), t.max_m.y(), t.max_m.x() - t.min_m.x(), t.max_m.y() - t.min_m.y(), hf.nx(),
             hf.ny(), hf.resolution_m());
  fmt::print("  height {:.2f} .. {:.2f} m (noise amplitude {:g} m, heightmap {}, {} ramps)\n", hf.min_height_m(),
             hf.max_height_m(), t.noise.amplitude_m, t.has_heightmap ? t.heightmap.png_path : "none", t.ramps.size());

  std::set<uint16_t> used = {t.base_material_id};
  for (const auto& r : t.regions) used.insert(r.material_id);
  for (const auto& v : w.vegetation) used.insert(v.material_id);
  for (const auto& s : w.solids) {
    used.insert(s.material_id);
    if (s.kind == sim::SolidKind::kTree) used.insert(s.canopy_material_id);
  }
  fmt::print("materials in use ({} of {} defined):\n", used.size(), w.materials.size());
  for (uint16_t id : used) {
    const sim::Material& m = w.materials[id];
    fmt::print("  {:>2} {:<12} {:<8} texture {:<11} color [{:.2f}, {:.2f}, {:.2f}]\n", m.id, m.name,
               m.true_class == sim::TrueClass::kObstacle ? "obstacle" : "ground", m.texture, m.color_rgb.x(),
               m.color_rgb.y(), m.color_rgb.z());
  }
  fmt::print("ground regions: {} (base {})\n", t.regions.size(), t.base_material);
  fmt::print("vegetation patches: {}\n", w.vegetation.size());
  for (const auto& v : w.vegetation) {
    fmt::print("  {:<16} {:<10} {:7.1f} m^2  {} {:.2f} m, {:g} /m^2\n", v.name, v.passable ? "passable" : "IMPASSABLE",
               sim::PolygonArea(v.polygon), v.material, v.blade_height_m, v.density_per_m2);
  }
  std::map<std::string, int> by_kind;
  for (const auto& s : w.solids) by_kind[KindName(s.kind)]++;
  std::string kinds;
  for (const auto& [k, n] : by_kind) kinds += fmt::format("{}{} {}", kinds.empty() ? "" : ", ", n, k);
  fmt::print("obstacles: {}{}\n", w.solids.size(), kinds.empty() ? "" : " (" + kinds + ")");
  const sim::Course& c = w.course;
  fmt::print("course: start ({:g}, {:g}) yaw {:g} deg -> goal ({:g}, {:g}), straight line {:.1f} m, tolerance {:g} m\n",
             c.start_m.x(), c.start_m.y(), c.start_yaw_rad * kRadToDeg, c.goal_m.x(), c.goal_m.y(),
             (c.goal_m - c.start_m).norm(), c.goal_tolerance_m);
  const sim::Lighting& light = c.lighting;
  fmt::print("  time limit {:g} s, origin {:.6f}, {:.6f} deg, sun azimuth {:.1f} deg elevation {:.1f} deg, seed {}\n",
             c.time_limit_s, c.origin_latitude_deg, c.origin_longitude_deg, light.sun_azimuth_rad * kRadToDeg,
             light.sun_elevation_rad * kRadToDeg, c.seed);
  fmt::print("  sky brightness {:g}, overcast {:g}, shadows {}\n", light.sky_brightness, light.overcast,
             light.shadows ? "on" : "off");
  const double total = static_cast<double>(truth.width()) * truth.height();
  fmt::print("true map: {} x {} cells at {:g} m, {:.1f} % obstacle\n", truth.width(), truth.height(), truth.cell_m(),
             100.0 * static_cast<double>(truth.CountObstacleCells()) / total);
  // The shortest way for a disc of 0.45 m radius (the vehicle's half-width
  // plus 0.1 m) on the true map: what the oracle could drive at best.
  if (const auto best = sim::TrueShortestPathLength(truth, c.start_m, c.goal_m, sim::kStartGoalClearance_m)) {
    fmt::print("  shortest true path (clearance {:g} m): {:.1f} m ({:.2f} x straight line)\n", sim::kStartGoalClearance_m,
               *best, *best / (c.goal_m - c.start_m).norm());
  } else {
    fmt::print("  WARNING: the goal cannot be reached on the true map with {:g} m clearance\n",
               sim::kStartGoalClearance_m);
  }
  if (!true_map_png.empty()) {
    sim::WriteTrueMapPng(truth, w, true_map_png);
    fmt::print("wrote {}\n", true_map_png);
  }
  return 0;
}

CommandRun SetUpCheck(CLI::App& app) {
  auto world = std::make_shared<std::string>("barrier");
  auto png = std::make_shared<std::string>();
  app.add_option("world", *world, "World file or name in worlds/ (default: barrier)");
  app.add_option("--true-map", *png, "Also write the true traversability map as a PNG (north up)");
  return [world, png]() { return RunCheck(*world, *png); };
}

const bool kRegistered = RegisterCommand({"check", "Validate a world file and print a summary of it", &SetUpCheck});

}  // namespace
}  // namespace lagr::tools
