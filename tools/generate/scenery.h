// Scenery: what every family's world has besides its layout -- gentle noise
// relief, humps (ramps up and down, steep or gentle) and trees, rocks and
// bales in the open, the sun, the world's own seed -- placed only in the open
// zones a family names, away from its routes, start and goal.
#pragma once

#include <vector>

#include "tools/generate/course_family.h"
#include "tools/generate/generator_random.h"

namespace lagr::generate {

// An axis-aligned rectangle of open ground, in the family's layout frame.
struct Zone {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  double width() const { return x1 - x0; }
  double height() const { return y1 - y0; }
};

// A hump: a ramp up at `slope_deg` over `ramp_m`, a flat top of `top_m`, and
// the same ramp down, `width_m` wide along `heading_deg` from `start` (the
// height is back to zero beyond it). Its flanks are as high as its top, so
// steep: a hump is crossed along its heading, not from the side.
void AddHump(WorldSpec& spec, Point start, double heading_deg, double width_m, double slope_deg, double ramp_m,
             double top_m);

// Noise relief (gentle: at most 0.15 m of the first octave), and in the zones
// at most one gentle hump (4 to 9 degrees) and one too steep to drive (30 to
// 40 degrees: a face the true map calls obstacle, off every route).
void DrawRelief(WorldSpec& spec, GeneratorRandom& random, const std::vector<Zone>& zones);

// Trees, rocks and bales in the zones, each at least 4 m from the start, the
// goal and each other.
void ScatterScenery(WorldSpec& spec, GeneratorRandom& random, const std::vector<Zone>& zones, int trees, int rocks,
                    int bales);

// The course of a layout along the line y = 0: start (0, 0) facing east, goal
// (goal_x, 0); the terrain from x = -12 to 12 m past the goal, y_min to y_max.
void SetStraightCourse(WorldSpec& spec, double goal_x, double time_limit_s, double y_min, double y_max);

// Sun azimuth anywhere, elevation 25 to 65 degrees; the course's seed.
void DrawSunAndSeed(WorldSpec& spec, GeneratorRandom& random);

}  // namespace lagr::generate
