#include "tools/generate/world_yaml.h"

#include <cmath>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "tools/common/atomic_file.h"
#include "tools/generate/seed_split.h"

namespace lagr::generate {
namespace {

// Millimetres, shortest form ("12.35", "-3", never "-0").
std::string Num(double v) {
  double r = std::round(v * 1000.0) / 1000.0;
  if (r == 0.0) r = 0.0;
  return fmt::format("{}", r);
}

YAML::Emitter& operator<<(YAML::Emitter& out, const Point& p) {
  return out << YAML::Flow << YAML::BeginSeq << Num(p[0]) << Num(p[1]) << YAML::EndSeq;
}

void EmitTriple(YAML::Emitter& out, const std::array<double, 3>& v) {
  out << YAML::Flow << YAML::BeginSeq << Num(v[0]) << Num(v[1]) << Num(v[2]) << YAML::EndSeq;
}

void EmitPolygon(YAML::Emitter& out, const Polygon& polygon) {
  out << YAML::Flow << YAML::BeginSeq;
  for (const Point& p : polygon) out << p;
  out << YAML::EndSeq;
}

void EmitTerrain(YAML::Emitter& out, const WorldSpec& s) {
  out << YAML::Key << "terrain" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "min" << YAML::Value << s.min << YAML::Key << "max" << YAML::Value << s.max;
  out << YAML::Key << "resolution_m" << YAML::Value << Num(s.resolution_m);
  out << YAML::Key << "base_material" << YAML::Value << s.base_material;
  out << YAML::Key << "noise" << YAML::Value << YAML::Flow << YAML::BeginMap;
  out << YAML::Key << "amplitude_m" << YAML::Value << Num(s.noise.amplitude_m);
  out << YAML::Key << "wavelength_m" << YAML::Value << Num(s.noise.wavelength_m);
  out << YAML::Key << "octaves" << YAML::Value << s.noise.octaves;
  out << YAML::Key << "persistence" << YAML::Value << Num(s.noise.persistence) << YAML::EndMap;
  if (!s.ramps.empty()) {
    out << YAML::Key << "ramps" << YAML::Value << YAML::BeginSeq;
    for (const RampSpec& r : s.ramps) {
      out << YAML::Flow << YAML::BeginMap << YAML::Key << "start" << YAML::Value << r.start;
      out << YAML::Key << "heading_deg" << YAML::Value << Num(r.heading_deg);
      out << YAML::Key << "length_m" << YAML::Value << Num(r.length_m);
      out << YAML::Key << "width_m" << YAML::Value << Num(r.width_m);
      out << YAML::Key << "slope_deg" << YAML::Value << Num(r.slope_deg);
      out << YAML::Key << "plateau" << YAML::Value << r.plateau << YAML::EndMap;
    }
    out << YAML::EndSeq;
  }
  if (!s.regions.empty()) {
    out << YAML::Key << "regions" << YAML::Value << YAML::BeginSeq;
    for (const RegionSpec& r : s.regions) {
      out << YAML::Flow << YAML::BeginMap << YAML::Key << "material" << YAML::Value << r.material;
      out << YAML::Key << "polygon" << YAML::Value;
      EmitPolygon(out, r.polygon);
      out << YAML::EndMap;
    }
    out << YAML::EndSeq;
  }
  out << YAML::EndMap;
}

void EmitObstacle(YAML::Emitter& out, const ObstacleSpec& o) {
  out << YAML::Flow << YAML::BeginMap;
  switch (o.kind) {
    case ObstacleKind::kFence:
      out << YAML::Key << "kind" << YAML::Value << "fence" << YAML::Key << "name" << YAML::Value << o.name;
      out << YAML::Key << "from" << YAML::Value << o.from << YAML::Key << "to" << YAML::Value << o.to;
      out << YAML::Key << "height_m" << YAML::Value << Num(o.height_m);
      break;
    case ObstacleKind::kTree:
      out << YAML::Key << "kind" << YAML::Value << "tree" << YAML::Key << "name" << YAML::Value << o.name;
      out << YAML::Key << "position" << YAML::Value << o.position;
      out << YAML::Key << "trunk_diameter_m" << YAML::Value << Num(o.trunk_diameter_m);
      out << YAML::Key << "trunk_height_m" << YAML::Value << Num(o.trunk_height_m);
      out << YAML::Key << "canopy_radius_m" << YAML::Value << Num(o.canopy_radius_m);
      break;
    case ObstacleKind::kRock:
    case ObstacleKind::kBale:
      out << YAML::Key << "kind" << YAML::Value << (o.kind == ObstacleKind::kRock ? "rock" : "bale");
      out << YAML::Key << "name" << YAML::Value << o.name;
      out << YAML::Key << "position" << YAML::Value << o.position;
      out << YAML::Key << "yaw_deg" << YAML::Value << Num(o.yaw_deg);
      out << YAML::Key << "size" << YAML::Value;
      EmitTriple(out, o.size);
      break;
  }
  out << YAML::EndMap;
}

}  // namespace

std::string WorldYaml(const GeneratedWorld& world) {
  const WorldSpec& s = world.spec;
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "name" << YAML::Value << s.name;
  out << YAML::Key << "description" << YAML::Value << s.description;
  if (!s.materials.empty()) {
    out << YAML::Key << "materials" << YAML::Value << YAML::BeginSeq;
    for (const MaterialOverride& m : s.materials) {
      out << YAML::Flow << YAML::BeginMap << YAML::Key << "name" << YAML::Value << m.name;
      out << YAML::Key << "color" << YAML::Value;
      EmitTriple(out, m.color);
      out << YAML::Key << "color_jitter" << YAML::Value << Num(m.color_jitter) << YAML::EndMap;
    }
    out << YAML::EndSeq;
  }
  EmitTerrain(out, s);
  if (!s.vegetation.empty()) {
    out << YAML::Key << "vegetation" << YAML::Value << YAML::BeginSeq;
    for (const PatchSpec& v : s.vegetation) {
      out << YAML::Flow << YAML::BeginMap << YAML::Key << "name" << YAML::Value << v.name;
      out << YAML::Key << "passable" << YAML::Value << v.passable;
      out << YAML::Key << "material" << YAML::Value << v.material;
      out << YAML::Key << "polygon" << YAML::Value;
      EmitPolygon(out, v.polygon);
      out << YAML::Key << "blade_height_m" << YAML::Value << Num(v.blade_height_m);
      out << YAML::Key << "density_per_m2" << YAML::Value << Num(v.density_per_m2) << YAML::EndMap;
    }
    out << YAML::EndSeq;
  }
  if (!s.obstacles.empty()) {
    out << YAML::Key << "obstacles" << YAML::Value << YAML::BeginSeq;
    for (const ObstacleSpec& o : s.obstacles) EmitObstacle(out, o);
    out << YAML::EndSeq;
  }
  const CourseSpec& c = s.course;
  out << YAML::Key << "course" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "start" << YAML::Value << c.start;
  out << YAML::Key << "start_yaw_deg" << YAML::Value << Num(c.start_yaw_deg);
  out << YAML::Key << "goal" << YAML::Value << c.goal;
  out << YAML::Key << "goal_tolerance_m" << YAML::Value << Num(c.goal_tolerance_m);
  out << YAML::Key << "time_limit_s" << YAML::Value << Num(c.time_limit_s);
  out << YAML::Key << "sun_azimuth_deg" << YAML::Value << Num(c.sun_azimuth_deg);
  out << YAML::Key << "sun_elevation_deg" << YAML::Value << Num(c.sun_elevation_deg);
  out << YAML::Key << "seed" << YAML::Value << c.seed;
  out << YAML::EndMap << YAML::EndMap;
  const CourseFamily* family = FindCourseFamily(world.family);
  std::string header = fmt::format("# {}: generated by `lagr generate {} --seed {}` (a {} seed); regenerate it rather "
                                   "than edit it.\n",
                                   s.name, world.family, world.seed, SeedSplitName(world.seed));
  if (family) header += fmt::format("# {}\n", family->summary());
  header += fmt::format("# layout, in the family's frame (start to goal is east; the course heading then turns it): {}\n",
                        world.layout);
  return header + out.c_str() + "\n";
}

GeneratedWorld WriteGeneratedWorld(const std::string& family, uint64_t seed, const std::string& path) {
  GeneratedWorld world = GenerateWorld(family, seed);
  WriteFileAtomically(path, std::string_view(WorldYaml(world)));
  return world;
}

}  // namespace lagr::generate
