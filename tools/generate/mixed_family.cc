#include "tools/generate/mixed_family.h"

#include <cmath>

#include <fmt/format.h>

#include "tools/generate/cul_de_sac_family.h"
#include "tools/generate/grass_family.h"
#include "tools/generate/material_palette.h"

namespace lagr::generate {
namespace {

// The salt of the family's streams.
constexpr uint64_t kSalt = 0x6d697865;  // "mixe"

// A fence 7 to 10 m wide across the straight line, 8 to 12 m east of x0, one
// end closed by bushes, passed by the other.
CourseStage AddFenceStage(GeneratedWorld& world, GeneratorRandom& random, double x0, double y_min, double y_max) {
  WorldSpec& s = world.spec;
  const double x = x0 + random.Uniform(8.0, 12.0, 0.5);
  const double north = random.Uniform(3.5, 5.0, 0.1), south = random.Uniform(3.5, 5.0, 0.1);
  ObstacleSpec fence;
  fence.kind = ObstacleKind::kFence;
  fence.name = "fence";
  fence.from = {x, -south};
  fence.to = {x, north};
  fence.height_m = random.Uniform(0.6, 1.0, 0.05);
  s.obstacles.push_back(fence);
  const bool closed_north = random.Chance(0.5);
  const double len = random.Uniform(5.0, 7.0, 0.5);
  const Polygon bushes = closed_north ? Rect(x - 1.0, north - 0.5, x + 4.0, north + len)
                                      : Rect(x - 1.0, -south - len, x + 4.0, -south + 0.5);
  s.vegetation.push_back({"fence_bushes", false, "brush", bushes, random.Uniform(1.2, 1.4, 0.05),
                          random.Uniform(450, 600, 10)});
  world.checks.push_back(TrueClassAt{"the fence stops the vehicle", {x, 0.0}, true, "fence"});
  CourseStage stage;
  stage.x_end = x + 4.0;
  stage.zones = {{x0, north + len + 3.0, x + 4.0, y_max - 1.0}, {x0, y_min + 1.0, x + 4.0, -south - len - 3.0}};
  stage.layout = fmt::format("fence at x {:g}, closed to the {}", x, closed_north ? "north" : "south");
  return stage;
}

}  // namespace

GeneratedWorld MixedFamily::Layout(uint64_t seed) const {
  FamilyStreams streams(seed, kSalt);
  GeneratorRandom& random = streams.layout;
  GeneratedWorld world;
  WorldSpec& s = world.spec;
  const double y_max = std::ceil(random.Uniform(24.0, 30.0));
  const double y_min = -std::ceil(random.Uniform(34.0, 40.0));
  // Two or three of the stages, in an order drawn from the seed (a Fisher-Yates shuffle).
  std::vector<int> kinds = {0, 1, 2};
  for (int i = 2; i > 0; --i) std::swap(kinds[static_cast<size_t>(i)], kinds[static_cast<size_t>(random.Int(0, i))]);
  kinds.resize(random.Chance(0.5) ? 2 : 3);
  double x = 0.0;
  std::vector<Zone> zones;
  std::vector<std::string> layout;
  // The grass stage claims a way round only 1.12 times longer: with other
  // stages before and after it, its detour (some 15 to 20 m) is a smaller part of the whole.
  for (int kind : kinds) {
    CourseStage stage = kind == 0   ? AddGrassStage(world, random, x, y_min, y_max, 1.12)
                        : kind == 1 ? AddPocketStage(world, random, x, y_min, y_max)
                                    : AddFenceStage(world, random, x, y_min, y_max);
    zones.insert(zones.end(), stage.zones.begin(), stage.zones.end());
    layout.push_back(stage.layout);
    x = stage.x_end + random.Uniform(2.0, 5.0, 0.5);
  }
  const double goal_x = x + random.Uniform(8.0, 14.0, 0.5);
  SetStraightCourse(s, goal_x, 600.0, y_min, y_max);
  world.checks.push_back(SightBlocked{"the straight line is blocked", s.course.start, s.course.goal});

  GeneratorRandom& materials = streams.materials;
  s.base_material = materials.Chance(0.6) ? "field_grass" : "mown_grass";
  s.materials = DrawMaterials(materials, materials.Chance(0.3),
                              {s.base_material, "dirt", "leaf_litter", "tall_grass", "brush", "fence", "canopy", "bark",
                               "rock"});
  GeneratorRandom& scenery = streams.scenery;
  zones.push_back({x, 4.0, s.max[0] - 1.0, y_max - 1.0});
  zones.push_back({x, y_min + 1.0, s.max[0] - 1.0, -4.0});
  DrawRelief(s, scenery, zones);
  ScatterScenery(s, scenery, zones, scenery.Int(3, 6), scenery.Int(1, 3), scenery.Int(0, 1));
  DrawSunAndSeed(s, scenery);
  s.description = "Stages along one course: " + fmt::format("{}", fmt::join(layout, "; ")) + ".";
  world.layout = fmt::format("goal {:g} m east; {}", goal_x, fmt::join(layout, "; "));
  return world;
}

}  // namespace lagr::generate
