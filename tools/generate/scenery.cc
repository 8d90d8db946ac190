#include "tools/generate/scenery.h"

#include <cmath>
#include <numbers>
#include <optional>

#include <fmt/format.h>

namespace lagr::generate {
namespace {

double Distance(const Point& a, const Point& b) { return std::hypot(a[0] - b[0], a[1] - b[1]); }

// A point in one of the zones (chosen in proportion to area) at least `clear_m`
// from every point of `avoid`; nullopt after some tries.
std::optional<Point> PlaceInZones(GeneratorRandom& random, const std::vector<Zone>& zones, double margin_m,
                                  const std::vector<Point>& avoid, double clear_m) {
  double total = 0.0;
  for (const Zone& z : zones) total += std::max(0.0, z.width() - 2 * margin_m) * std::max(0.0, z.height() - 2 * margin_m);
  if (total <= 0.0) return std::nullopt;
  for (int attempt = 0; attempt < 40; ++attempt) {
    double pick = random.Uniform(0.0, total);
    for (const Zone& z : zones) {
      const double w = std::max(0.0, z.width() - 2 * margin_m), h = std::max(0.0, z.height() - 2 * margin_m);
      if (pick > w * h) {
        pick -= w * h;
        continue;
      }
      const Point p{random.Uniform(z.x0 + margin_m, z.x1 - margin_m, 0.1),
                    random.Uniform(z.y0 + margin_m, z.y1 - margin_m, 0.1)};
      bool clear = true;
      for (const Point& a : avoid) clear = clear && Distance(p, a) >= clear_m;
      if (clear) return p;
      break;
    }
  }
  return std::nullopt;
}

std::vector<Point> CourseEnds(const WorldSpec& spec) { return {spec.course.start, spec.course.goal}; }

}  // namespace

void AddHump(WorldSpec& spec, Point start, double heading_deg, double width_m, double slope_deg, double ramp_m,
             double top_m) {
  const double h = heading_deg * std::numbers::pi / 180.0;
  const Point down{start[0] + (ramp_m + top_m) * std::cos(h), start[1] + (ramp_m + top_m) * std::sin(h)};
  spec.ramps.push_back({start, heading_deg, ramp_m, width_m, slope_deg, true});
  spec.ramps.push_back({down, heading_deg, ramp_m, width_m, -slope_deg, true});
}

void DrawRelief(WorldSpec& spec, GeneratorRandom& random, const std::vector<Zone>& zones) {
  spec.noise.amplitude_m = random.Uniform(0.04, 0.15, 0.01);
  spec.noise.wavelength_m = random.Uniform(10.0, 20.0, 0.5);
  spec.noise.octaves = random.Int(2, 3);
  spec.noise.persistence = 0.5;
  // Humps along east or north in the layout frame, inside a zone with 2 m to spare.
  struct Kind {
    double slope_lo, slope_hi, ramp_lo, ramp_hi;
    double chance;
  };
  for (const Kind& k : {Kind{4.0, 9.0, 3.0, 5.0, 0.7}, Kind{30.0, 40.0, 1.5, 2.5, 0.7}}) {
    if (!random.Chance(k.chance)) continue;
    const double slope = random.Uniform(k.slope_lo, k.slope_hi, 0.5);
    const double ramp = random.Uniform(k.ramp_lo, k.ramp_hi, 0.1);
    const double top = random.Uniform(1.0, 3.0, 0.1);
    const double width = random.Uniform(3.0, 5.0, 0.1);
    const bool east = random.Chance(0.5);
    const double along = 2 * ramp + top;
    std::vector<Zone> fits;
    for (const Zone& z : zones) {
      const double len = east ? z.width() : z.height(), wid = east ? z.height() : z.width();
      if (len >= along + 4.0 && wid >= width + 4.0) fits.push_back(z);
    }
    if (fits.empty()) continue;
    const Zone& z = random.Pick(fits);
    Point start;
    if (east) {
      start = {random.Uniform(z.x0 + 2.0, z.x1 - 2.0 - along, 0.1),
               random.Uniform(z.y0 + 2.0 + width / 2, z.y1 - 2.0 - width / 2, 0.1)};
    } else {
      start = {random.Uniform(z.x0 + 2.0 + width / 2, z.x1 - 2.0 - width / 2, 0.1),
               random.Uniform(z.y0 + 2.0, z.y1 - 2.0 - along, 0.1)};
    }
    AddHump(spec, start, east ? 0.0 : 90.0, width, slope, ramp, top);
  }
}

void ScatterScenery(WorldSpec& spec, GeneratorRandom& random, const std::vector<Zone>& zones, int trees, int rocks,
                    int bales) {
  std::vector<Point> taken = CourseEnds(spec);
  for (int i = 0; i < trees; ++i) {
    const auto p = PlaceInZones(random, zones, 3.0, taken, 4.0);
    if (!p) continue;
    taken.push_back(*p);
    ObstacleSpec t;
    t.kind = ObstacleKind::kTree;
    t.name = fmt::format("tree_{}", i + 1);
    t.position = *p;
    t.trunk_diameter_m = random.Uniform(0.3, 0.55, 0.05);
    t.trunk_height_m = random.Uniform(2.8, 3.8, 0.1);
    t.canopy_radius_m = random.Uniform(2.0, 3.2, 0.1);
    spec.obstacles.push_back(t);
  }
  for (int i = 0; i < rocks + bales; ++i) {
    const auto p = PlaceInZones(random, zones, 1.5, taken, 4.0);
    if (!p) continue;
    taken.push_back(*p);
    ObstacleSpec o;
    o.position = *p;
    o.yaw_deg = random.Uniform(0.0, 180.0, 1.0);
    if (i < rocks) {
      o.kind = ObstacleKind::kRock;
      o.name = fmt::format("rock_{}", i + 1);
      o.size = {random.Uniform(0.7, 1.4, 0.1), random.Uniform(0.6, 1.0, 0.1), random.Uniform(0.4, 0.7, 0.05)};
    } else {
      o.kind = ObstacleKind::kBale;
      o.name = fmt::format("bale_{}", i - rocks + 1);
      o.size = {1.2, 0.9, 0.9};
    }
    spec.obstacles.push_back(o);
  }
}

void SetStraightCourse(WorldSpec& spec, double goal_x, double time_limit_s, double y_min, double y_max) {
  spec.course.start = {0.0, 0.0};
  spec.course.start_yaw_deg = 0.0;
  spec.course.goal = {goal_x, 0.0};
  spec.course.time_limit_s = time_limit_s;
  spec.min = {-12.0, y_min};
  spec.max = {std::ceil(goal_x + 12.0), y_max};
}

void DrawSunAndSeed(WorldSpec& spec, GeneratorRandom& random) {
  spec.course.sun_azimuth_deg = random.Uniform(0.0, 360.0, 0.5);
  spec.course.sun_elevation_deg = random.Uniform(25.0, 65.0, 0.5);
  spec.course.seed = random.Int(1, 2000000000);
}

}  // namespace lagr::generate
