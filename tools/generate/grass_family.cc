#include "tools/generate/grass_family.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "tools/generate/material_palette.h"

namespace lagr::generate {
namespace {

// The salt of the family's streams.
constexpr uint64_t kSalt = 0x67726173;  // "gras"

// Impassable vegetation: brush, or tall grass too dense to drive.
PatchSpec Wall(const std::string& name, Polygon polygon, GeneratorRandom& random) {
  if (random.Chance(0.5)) {
    return {name, false, "brush", std::move(polygon), random.Uniform(1.2, 1.4, 0.05), random.Uniform(450, 600, 10)};
  }
  return {name, false, "tall_grass", std::move(polygon), random.Uniform(0.9, 1.1, 0.05), random.Uniform(900, 1300, 10)};
}

Point Centre(const Polygon& p) {
  Point c{0.0, 0.0};
  for (const Point& q : p) {
    c[0] += q[0] / static_cast<double>(p.size());
    c[1] += q[1] / static_cast<double>(p.size());
  }
  return c;
}

}  // namespace

CourseStage AddGrassStage(GeneratedWorld& world, GeneratorRandom& random, double x0, double y_min, double y_max,
                          double min_ratio) {
  WorldSpec& s = world.spec;
  const double m = x0 + random.Uniform(12.0, 18.0, 0.5);
  const double depth = random.Uniform(4.0, 8.0, 0.1);
  const double north = random.Uniform(5.0, 9.0, 0.1);
  const double south = random.Uniform(5.0, 9.0, 0.1);
  const double tilt = random.Uniform(-2.0, 2.0, 0.1);  // the band's north end shifted east by this
  const double wall_south = std::min(random.Uniform(22.0, 30.0, 0.5), -y_min - 6.0);
  const Polygon band = {{m, -south}, {m + depth, -south}, {m + depth + tilt, north}, {m + tilt, north}};
  const double grass_height = random.Uniform(0.7, 1.0, 0.05);
  s.vegetation.push_back({"grass_band", true, "tall_grass", band, grass_height, random.Uniform(200, 350, 10)});
  const PatchSpec north_wall = Wall("wall_north", Rect(m + tilt, north, m + depth + tilt, y_max), random);
  const PatchSpec south_wall = Wall("wall_south", Rect(m, -wall_south, m + depth, -south), random);
  s.vegetation.push_back(north_wall);
  s.vegetation.push_back(south_wall);
  world.checks.push_back(StraightLineInto{"the straight line runs into the passable grass", {x0, 0.0}, band});
  world.checks.push_back(FasterWay{"through the passable grass is shorter than round its walls", {band}, {}, min_ratio});
  world.checks.push_back(TrueClassAt{"the band of tall grass is passable", Centre(band), false, "tall_grass"});
  world.checks.push_back(TrueClassAt{"the north wall is not", {m + tilt + depth / 2, north + 3.0}, true, north_wall.material});
  world.checks.push_back(TrueClassAt{"the south wall is not", {m + depth / 2, -south - 3.0}, true, south_wall.material});
  CourseStage stage;
  stage.x_end = m + depth + std::max(tilt, 0.0);
  const double west = std::min(m, m + tilt) - 3.0;
  stage.zones = {{x0, 3.0, west, y_max - 1.0}, {x0, y_min + 1.0, west, -3.0}};
  stage.layout = fmt::format("grass band x {:g}..{:g} ({:g} m high), walls of {} and {}, the south one to y {:g}", m,
                             m + depth, grass_height, north_wall.material, south_wall.material, -wall_south);
  return stage;
}

GeneratedWorld GrassFamily::Layout(uint64_t seed) const {
  FamilyStreams streams(seed, kSalt);
  GeneratorRandom& random = streams.layout;
  GeneratedWorld world;
  WorldSpec& s = world.spec;
  const double y_max = std::ceil(random.Uniform(22.0, 30.0));
  const double y_min = -std::ceil(random.Uniform(34.0, 40.0));
  const CourseStage band = AddGrassStage(world, random, 0.0, y_min, y_max, 1.4);
  const double goal_x = band.x_end + random.Uniform(12.0, 20.0, 0.5);
  SetStraightCourse(s, goal_x, 400.0, y_min, y_max);
  // Tufts of the same passable grass in the start field, off the straight line.
  const int tufts = random.Int(2, 4);
  for (int i = 0; i < tufts; ++i) {
    const double side = random.Uniform(1.5, 2.5, 0.1);
    const double x = random.Uniform(-8.0, band.zones.front().x1 - side - 1.0, 0.1);
    const double y = random.Chance(0.5) ? random.Uniform(2.5, 9.0, 0.1) : -random.Uniform(2.5, 9.0, 0.1) - side;
    s.vegetation.push_back({fmt::format("tuft_{}", i + 1), true, "tall_grass", Rect(x, y, x + side, y + side),
                            random.Uniform(0.7, 0.9, 0.05), random.Uniform(200, 300, 10)});
  }
  GeneratorRandom& materials = streams.materials;
  s.base_material = materials.Chance(0.5) ? "field_grass" : "mown_grass";
  s.materials = DrawMaterials(materials, materials.Chance(0.25),
                              {s.base_material, "tall_grass", "brush", "canopy", "bark", "rock"});
  GeneratorRandom& scenery = streams.scenery;
  std::vector<Zone> zones = {{band.x_end + 3.0, 3.0, s.max[0] - 1.0, y_max - 1.0},
                             {band.x_end + 3.0, y_min + 1.0, s.max[0] - 1.0, -3.0}};
  // The start field's zones hold the tufts: scenery keeps to their outer parts.
  for (const Zone& z : band.zones) zones.push_back(z.y0 > 0 ? Zone{z.x0, 11.0, z.x1, z.y1} : Zone{z.x0, z.y0, z.x1, -11.0});
  DrawRelief(s, scenery, zones);
  ScatterScenery(s, scenery, zones, scenery.Int(2, 5), scenery.Int(0, 2), scenery.Int(0, 1));
  DrawSunAndSeed(s, scenery);
  s.description = "A band of passable tall grass across the straight line that stereo sees as an obstacle, between "
                  "walls of impassable vegetation; the way round is much longer.";
  world.layout = fmt::format("goal {:g} m east; {}", goal_x, band.layout);
  return world;
}

}  // namespace lagr::generate
