#include "tools/generate/cul_de_sac_family.h"

#include <cmath>

#include <fmt/format.h>

#include "tools/generate/material_palette.h"

namespace lagr::generate {
namespace {

// The salt of the family's streams.
constexpr uint64_t kSalt = 0x63756c64;  // "culd"

}  // namespace

CourseStage AddPocketStage(GeneratedWorld& world, GeneratorRandom& random, double x0, double y_min, double y_max) {
  WorldSpec& s = world.spec;
  const double mouth = x0 + random.Uniform(8.0, 14.0, 0.5);
  const double depth = random.Uniform(12.0, 22.0, 0.5);
  const double inner = random.Uniform(5.0, 8.0, 0.1);
  const double off = random.Uniform(-(inner / 2 - 1.5), inner / 2 - 1.5, 0.1);
  const double side = random.Uniform(3.0, 4.5, 0.1);
  const double end_wall = random.Uniform(3.0, 5.0, 0.1);
  const double far = mouth + depth;
  const double lo = off - inner / 2, hi = off + inner / 2;
  const std::string wall_material = random.Chance(0.75) ? "brush" : "tall_grass";
  const double height = wall_material == "brush" ? random.Uniform(1.2, 1.4, 0.05) : random.Uniform(0.9, 1.1, 0.05);
  const double density = wall_material == "brush" ? random.Uniform(450, 600, 10) : random.Uniform(900, 1300, 10);
  s.regions.push_back({random.Chance(0.5) ? "dirt" : "leaf_litter", Rect(mouth, lo, far, hi)});
  s.vegetation.push_back({"pocket_north_wall", false, wall_material, Rect(mouth, hi, far, hi + side), height, density});
  s.vegetation.push_back({"pocket_south_wall", false, wall_material, Rect(mouth, lo - side, far, lo), height, density});
  s.vegetation.push_back(
      {"pocket_end_wall", false, wall_material, Rect(far, lo - side, far + end_wall, hi + side), height, density});
  world.checks.push_back(StraightLineInto{"the straight line runs into the pocket", {x0, 0.0}, Rect(mouth, lo, far, hi)});
  world.checks.push_back(DeadEnd{"the pocket is a dead end", Rect(mouth, lo, far, hi), Rect(mouth, lo, mouth + 1.5, hi),
                                 {far - 1.5, off}});
  CourseStage stage;
  stage.x_end = far + end_wall;
  stage.zones = {{x0, hi + side + 3.0, stage.x_end, y_max - 1.0}, {x0, y_min + 1.0, stage.x_end, lo - side - 3.0}};
  stage.layout = fmt::format("pocket x {:g}..{:g}, {:g} m wide, walls of {}", mouth, far, inner, wall_material);
  return stage;
}

GeneratedWorld CulDeSacFamily::Layout(uint64_t seed) const {
  FamilyStreams streams(seed, kSalt);
  GeneratorRandom& random = streams.layout;
  GeneratedWorld world;
  WorldSpec& s = world.spec;
  const double y_max = std::ceil(random.Uniform(18.0, 26.0));
  const double y_min = -std::ceil(random.Uniform(18.0, 26.0));
  const CourseStage pocket = AddPocketStage(world, random, 0.0, y_min, y_max);
  const double goal_x = pocket.x_end + random.Uniform(6.0, 12.0, 0.5);
  SetStraightCourse(s, goal_x, 400.0, y_min, y_max);
  world.checks.push_back(SightBlocked{"the goal is hidden behind the pocket's end", s.course.start, s.course.goal});

  GeneratorRandom& materials = streams.materials;
  s.base_material = materials.Chance(0.7) ? "field_grass" : "mown_grass";
  s.materials = DrawMaterials(materials, materials.Chance(0.25),
                              {s.base_material, "dirt", "leaf_litter", "brush", "tall_grass", "canopy", "bark", "rock"});
  GeneratorRandom& scenery = streams.scenery;
  std::vector<Zone> zones = pocket.zones;
  zones.push_back({pocket.x_end + 2.0, y_min + 1.0, s.max[0] - 1.0, -4.0});
  zones.push_back({pocket.x_end + 2.0, 4.0, s.max[0] - 1.0, y_max - 1.0});
  DrawRelief(s, scenery, zones);
  ScatterScenery(s, scenery, zones, scenery.Int(3, 6), scenery.Int(1, 3), scenery.Int(0, 1));
  DrawSunAndSeed(s, scenery);
  s.description = "A pocket walled by vegetation on the straight line, open toward the start, closed at its far end.";
  world.layout = fmt::format("goal {:g} m east; {}", goal_x, pocket.layout);
  return world;
}

}  // namespace lagr::generate
