#include "tools/generate/barrier_family.h"

#include <cmath>

#include <fmt/format.h>

#include "tools/generate/material_palette.h"
#include "tools/generate/scenery.h"

namespace lagr::generate {
namespace {

// The salt of the family's streams.
constexpr uint64_t kSalt = 0x62617272;  // "barr"

PatchSpec Bushes(const std::string& name, Polygon polygon, GeneratorRandom& random) {
  return {name, false, "brush", std::move(polygon), random.Uniform(1.2, 1.4, 0.05), random.Uniform(450, 600, 10)};
}

}  // namespace

GeneratedWorld BarrierFamily::Layout(uint64_t seed) const {
  FamilyStreams streams(seed, kSalt);
  GeneratorRandom& random = streams.layout;
  GeneratedWorld world;
  WorldSpec& s = world.spec;
  // The block of bushes, x a..b, y ys..top (the terrain's north edge); the
  // corridor, w wide, enters it on the straight line (y -w/2..w/2).
  const bool blocked = random.Chance(0.35);
  const double w = random.Uniform(3.0, 3.6, 0.1);
  const double a = random.Uniform(12.0, 18.0, 0.5);
  const double south = random.Uniform(3.0, 5.0, 0.1);
  const double ys = -w / 2 - south;
  const int lanes = blocked ? 1 : (random.Chance(0.5) ? 2 : 4);
  const double lane_m = lanes == 4 ? random.Uniform(14.0, 22.0, 0.5) : random.Uniform(18.0, 28.0, 0.5);
  const double wall = random.Uniform(4.0, 6.0, 0.1);
  const double stub = random.Uniform(4.0, 6.0, 0.1);
  const double corridor_top = w / 2 + lane_m;
  const double top = std::ceil(corridor_top + random.Uniform(3.0, 4.0));
  std::vector<double> lane_x;
  for (int k = 0; k < lanes; ++k) lane_x.push_back(a + stub + k * (w + wall));
  const double b = blocked ? a + stub + w + random.Uniform(14.0, 22.0, 0.5) : lane_x.back() + w + stub;
  const double goal_x = b + random.Uniform(8.0, 14.0, 0.5);
  s.course.start = {0.0, 0.0};
  s.course.goal = {goal_x, 0.0};
  s.course.start_yaw_deg = 0.0;
  s.course.time_limit_s = blocked ? 600.0 : (lanes == 4 ? 900.0 : 700.0);
  // The easy side: a road south of the block, reached round the fence's west end.
  const Point fence_west{random.Uniform(3.5, 6.0, 0.1), random.Uniform(-7.0, -5.0, 0.1)};
  const Point fence_east{a + 1.0, ys + 1.0};
  const double road_y = ys - random.Uniform(4.0, 7.0, 0.1);
  const double road_half = random.Uniform(1.5, 2.2, 0.1);
  s.min = {-12.0, std::floor(road_y - road_half - random.Uniform(8.0, 12.0))};
  s.max = {std::ceil(goal_x + 10.0), top};

  const std::string road = random.Chance(0.7) ? "road" : "dirt";
  s.regions.push_back({road, {{-6.0, fence_west[1] + 1.0}, {-6.0, fence_west[1] - 3.0}, {fence_west[0], road_y - road_half},
                              {fence_west[0], road_y + road_half}}});
  s.regions.push_back({road, Rect(fence_west[0], road_y - road_half, goal_x + road_half, road_y + road_half)});
  s.regions.push_back({road, Rect(goal_x - road_half, road_y + road_half, goal_x + road_half, -1.0)});
  const std::string floor = random.Chance(0.7) ? "leaf_litter" : "dirt";
  const double x0 = lane_x.front();
  s.regions.push_back({floor, Rect(a, -w / 2, x0 + w, w / 2)});
  s.vegetation.push_back(Bushes("bushes_south", Rect(a, ys, b, -w / 2), random));
  s.vegetation.push_back(Bushes("bushes_west", Rect(a, w / 2, x0, top), random));
  if (blocked) {
    s.regions.push_back({floor, Rect(x0, -w / 2, x0 + w, corridor_top)});
    s.vegetation.push_back(Bushes("bushes_pocket_end", Rect(x0, corridor_top, x0 + w, top), random));
    s.vegetation.push_back(Bushes("bushes_east", Rect(x0 + w, -w / 2, b, top), random));
  } else {
    const double xn = lane_x.back();
    for (int k = 0; k < lanes; ++k) {
      s.regions.push_back({floor, Rect(lane_x[k], -w / 2, lane_x[k] + w, corridor_top)});
      if (k + 1 == lanes) break;
      // Lanes k and k + 1 join at the top when k is even, at the bottom when odd.
      const bool top_join = k % 2 == 0;
      const double wx0 = lane_x[k] + w, wx1 = lane_x[k + 1];
      if (top_join) {
        s.regions.push_back({floor, Rect(lane_x[k], corridor_top - w, lane_x[k + 1] + w, corridor_top)});
        s.vegetation.push_back(Bushes(fmt::format("bushes_wall_{}", k + 1), Rect(wx0, -w / 2, wx1, corridor_top - w), random));
      } else {
        s.regions.push_back({floor, Rect(lane_x[k], -w / 2, lane_x[k + 1] + w, w / 2)});
        s.vegetation.push_back(Bushes(fmt::format("bushes_wall_{}", k + 1), Rect(wx0, w / 2, wx1, corridor_top), random));
      }
    }
    s.regions.push_back({floor, Rect(xn, -w / 2, b, w / 2)});
    s.vegetation.push_back(Bushes("bushes_north", Rect(x0, corridor_top, xn + w, top), random));
    s.vegetation.push_back(Bushes("bushes_east", Rect(xn + w, w / 2, b, top), random));
  }
  ObstacleSpec fence;
  fence.kind = ObstacleKind::kFence;
  fence.name = "barrier";
  fence.from = fence_east;
  fence.to = fence_west;
  fence.height_m = random.Uniform(0.6, 0.8, 0.05);
  s.obstacles.push_back(fence);

  GeneratorRandom& materials = streams.materials;
  s.base_material = materials.Chance(0.7) ? "field_grass" : "mown_grass";
  s.materials = DrawMaterials(materials, materials.Chance(0.25),
                              {s.base_material, road, floor, "brush", "fence", "canopy", "bark", "rock"});
  GeneratorRandom& scenery = streams.scenery;
  const std::vector<Zone> zones = {{-11.0, w / 2 + 3.0, a - 3.0, top - 1.0},
                                   {a, s.min[1] + 1.0, goal_x + 9.0, road_y - road_half - 3.0},
                                   {-11.0, s.min[1] + 1.0, fence_west[0] - 2.0, fence_west[1] - 5.0}};
  DrawRelief(s, scenery, zones);
  ScatterScenery(s, scenery, zones, scenery.Int(3, 6), scenery.Int(1, 3), scenery.Int(0, 2));
  DrawSunAndSeed(s, scenery);

  world.checks.push_back(StraightLineInto{"the straight line runs into the corridor through the bushes",
                                          {0.0, 0.0}, Rect(a, -w / 2, a + stub, w / 2)});
  world.checks.push_back(FasterWay{"the easy side behind the fence is shorter than the bushes' side",
                                   {Rect(a, s.min[1], b, ys)},
                                   {Rect(a, -w / 2, a + 2.0, w / 2)},
                                   blocked ? 1.0 : 1.3});
  if (blocked) {
    world.checks.push_back(DeadEnd{"the corridor through the bushes is a dead end", Rect(a, -w / 2, x0 + w, corridor_top),
                                   Rect(a, -w / 2, a + 1.5, w / 2), {x0 + w / 2, corridor_top - 1.5}});
  }
  const Point fence_mid{(fence_east[0] + fence_west[0]) / 2, (fence_east[1] + fence_west[1]) / 2};
  world.checks.push_back(TrueClassAt{"the low fence stops the vehicle", fence_mid, true, "fence"});
  s.description = blocked
                      ? "The straight line leads into bushes whose corridor is a dead end; a low fence hides the easy "
                        "side, a road round the bushes' far end."
                      : "The straight line leads into bushes whose only way through is a long winding corridor; a "
                        "low fence hides the easy side, a road round the bushes' far end.";
  world.layout = fmt::format("goal {:g} m east; bushes x {:g}..{:g} to the north edge; corridor {:g} m wide, {}; fence "
                             "{:g} m high",
                             goal_x, a, b, w,
                             blocked ? fmt::format("blocked after {:g} m", lane_m)
                                     : fmt::format("{} lanes of {:g} m", lanes, lane_m),
                             fence.height_m);
  return world;
}

}  // namespace lagr::generate
