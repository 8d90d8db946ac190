#include "tools/generate/lane_family.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "tools/generate/material_palette.h"
#include "tools/generate/scenery.h"

namespace lagr::generate {
namespace {

// The salt of the family's streams.
constexpr uint64_t kSalt = 0x6c616e65;  // "lane"

}  // namespace

GeneratedWorld LaneFamily::Layout(uint64_t seed) const {
  FamilyStreams streams(seed, kSalt);
  GeneratorRandom& random = streams.layout;
  GeneratedWorld world;
  WorldSpec& s = world.spec;
  const double lw = random.Uniform(3.6, 4.4, 0.1);  // lane width
  const double bw = random.Uniform(3.2, 4.0, 0.1);  // brush band width
  const double half = lw / 2;
  const double band_h = random.Uniform(1.1, 1.3, 0.05);
  const double band_d = random.Uniform(420, 520, 10);
  const auto band = [&](const std::string& name, Polygon p) {
    s.vegetation.push_back({name, false, "brush", std::move(p), band_h, band_d});
  };
  const auto mown = [&](Polygon p) { s.regions.push_back({"mown_grass", std::move(p)}); };
  // The split round an island (channels 3 m wide, the island 3 m wide).
  const bool split = random.Chance(0.5);
  const double s0 = random.Uniform(6.0, 9.0, 0.5);
  const double s1 = s0 + random.Uniform(10.0, 14.0, 0.5);
  const double c = (split ? s1 : 6.0) + random.Uniform(8.0, 14.0, 0.5);  // the crossing's west edge
  const double cw = random.Uniform(3.6, 4.4, 0.1);                       // crossing lane width
  const double branch = random.Uniform(26.0, 36.0, 0.5);                 // north branch, main lane to arm top
  const double yb = half + branch;                                       // the arm's north edge
  const double arm = random.Uniform(15.0, 22.0, 0.5);                    // the arm's length east
  const double arm_end = c + cw + arm;                                   // where the dead end starts
  const double end_x = arm_end + 5.0;
  const double field = arm_end + random.Uniform(3.0, 7.0, 0.5);  // the lane reaches the field
  const double stub = random.Uniform(bw + 3.5, bw + 7.0, 0.5);
  const Point goal{end_x + random.Uniform(9.0, 14.0, 0.5), yb - cw / 2 + random.Uniform(-3.0, 3.0, 0.5)};
  s.course.start = {0.0, 0.0};
  s.course.goal = goal;
  s.course.time_limit_s = 600.0;
  const double y_min = std::floor(-half - stub - 4.0 - random.Uniform(10.0, 14.0));
  const double y_max = std::ceil(yb + bw + random.Uniform(10.0, 14.0));
  s.min = {-15.0, y_min};
  s.max = {std::ceil(goal[0] + 12.0), y_max};

  // The main lane and its bands.
  mown(Rect(-5.0, -half, field, half));
  band("behind_start", Rect(-8.0, -half - bw, -5.0, half + bw));
  if (split) {
    const double ch = 1.5, cwid = 3.0;  // island half-width, channel width
    mown(Rect(s0, ch, s1, ch + cwid));
    mown(Rect(s0, -ch - cwid, s1, -ch));
    band("north_band_1", Rect(-5.0, half, s0, half + bw));
    band("north_band_split", Rect(s0, ch + cwid, s1, ch + cwid + bw));
    band("north_band_2", Rect(s1, half, c, half + bw));
    band("south_band_1", Rect(-5.0, -half - bw, s0, -half));
    band("south_band_split", Rect(s0, -ch - cwid - bw, s1, -ch - cwid));
    band("south_band_2", Rect(s1, -half - bw, c, -half));
    band("split_island", Rect(s0 + 2.0, -ch, s1 - 2.0, ch));
  } else {
    band("north_band_1", Rect(-5.0, half, c, half + bw));
    band("south_band_1", Rect(-5.0, -half - bw, c, -half));
  }
  band("north_band_3", Rect(c + cw, half, field - 4.0, half + bw));
  band("south_band_3", Rect(c + cw, -half - bw, field, -half));
  // The crossing lane: its north branch turns east toward the goal and dead-ends.
  mown(Rect(c, half, c + cw, yb));
  mown(Rect(c + cw, yb - cw, arm_end, yb));
  band("branch_west_band", Rect(c - bw, half + bw, c, yb + bw));
  band("branch_east_band", Rect(c + cw, half + bw, c + cw + bw, yb - cw));
  band("arm_south_band", Rect(c + cw + bw, yb - cw - bw, end_x, yb - cw));
  band("arm_north_band", Rect(c, yb, end_x, yb + bw));
  s.vegetation.push_back({"branch_end_grass", false, "tall_grass", Rect(arm_end, yb - cw, arm_end + 3.0, yb),
                          random.Uniform(0.9, 1.1, 0.05), random.Uniform(1000, 1300, 10)});
  band("branch_end_brush", Rect(arm_end + 3.0, yb - cw, end_x, yb));
  const double inner_x1 = std::min(c + cw + bw + random.Uniform(10.0, 14.0, 0.5), field - 5.0);
  const double inner_y1 = yb - cw - bw - random.Uniform(3.0, 5.0, 0.5);
  s.vegetation.push_back({"goalward_grass", false, "tall_grass", Rect(c + cw + bw, half + bw, inner_x1, inner_y1),
                          random.Uniform(0.9, 1.1, 0.05), random.Uniform(1000, 1300, 10)});
  // The south stub, closed.
  mown(Rect(c, -half - stub, c + cw, -half));
  band("stub_west_band", Rect(c - bw, -half - stub - 4.0, c, -half - bw));
  band("stub_east_band", Rect(c + cw, -half - stub - 4.0, c + cw + bw, -half - bw));
  band("stub_end", Rect(c, -half - stub - 4.0, c + cw, -half - stub));
  // Where the lane meets the field: tall grass on its left that looks passable and is not.
  const Polygon lane_end = Rect(field - 4.0, half, field + 2.0, half + random.Uniform(8.0, 11.0, 0.5));
  s.vegetation.push_back({"lane_end_grass", false, "tall_grass", lane_end, random.Uniform(0.9, 1.1, 0.05),
                          random.Uniform(1000, 1300, 10)});
  if (random.Chance(0.6)) {
    const double gx = field + random.Uniform(6.0, 12.0, 0.5), gy = -half - random.Uniform(6.0, 12.0, 0.5);
    s.vegetation.push_back({"field_grass_patch", true, "tall_grass", Rect(gx, gy - 6.0, gx + 6.0, gy),
                            random.Uniform(0.7, 0.9, 0.05), random.Uniform(200, 300, 10)});
  }

  GeneratorRandom& materials = streams.materials;
  s.base_material = "field_grass";
  const bool dry = materials.Chance(0.7);
  s.materials = DrawMaterials(materials, dry,
                              {"mown_grass", "field_grass", "tall_grass", "brush", "canopy", "leaf_litter", "bark", "rock"});
  GeneratorRandom& scenery = streams.scenery;
  const std::vector<Zone> zones = {{-14.0, half + bw + 2.0, c - bw - 2.0, y_max - 1.0},
                                   {-14.0, y_min + 1.0, c - bw - 2.0, -half - bw - 2.0},
                                   {c + cw + bw + 2.0, y_min + 1.0, s.max[0] - 1.0, -half - bw - 14.0}};
  DrawRelief(s, scenery, zones);
  ScatterScenery(s, scenery, zones, scenery.Int(4, 7), scenery.Int(1, 2), 0);
  DrawSunAndSeed(s, scenery);

  const Polygon branch_floor = {{c, half + bw},       {c + cw, half + bw}, {c + cw, yb - cw},
                                {arm_end, yb - cw},   {arm_end, yb},       {c, yb}};
  const Point dead_end{arm_end - 1.5, yb - cw / 2};
  world.checks.push_back(DeadEnd{"the branch toward the goal is a dead end", branch_floor,
                                 Rect(c, half + bw, c + cw, half + bw + 1.5), dead_end});
  world.checks.push_back(DeadEnd{"the south stub is closed", Rect(c, -half - stub, c + cw, -half - bw),
                                 Rect(c, -half - bw - 1.5, c + cw, -half - bw), {c + cw / 2, -half - stub + 1.5}});
  world.checks.push_back(SightBlocked{"the dead end is hidden from the crossing", {c + cw / 2, 0.0}, dead_end});
  world.checks.push_back(TrueClassAt{"the grass where the lane meets the field is impassable",
                                     {field - 1.0, half + 3.0}, true, "tall_grass"});
  s.description = "A mown lane between brush bands crosses a lane whose branch toward the goal turns and dead-ends "
                  "in impassable grass and brush, then reaches an open field with the goal across it.";
  world.layout = fmt::format("lane {:g} m wide{}; crossing at x {:g}; branch {:g} m north, then {:g} m east to a "
                             "dead end at x {:g}; field from x {:g}; goal ({:g}, {:g}); {} colours",
                             lw, split ? fmt::format(", split x {:g}..{:g}", s0, s1) : "", c, branch, arm, arm_end,
                             field, goal[0], goal[1], dry ? "dry" : "green");
  return world;
}

}  // namespace lagr::generate
