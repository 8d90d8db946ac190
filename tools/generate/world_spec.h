// WorldSpec: a generated world as plain data, key for key what a world file
// holds (docs/worlds.md), before it is written as YAML (world_yaml.h). Only
// the keys the generators vary are here; the loader's defaults fill the rest.
// Points are [east, north] metres; angles are degrees, as in the file.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace lagr::generate {

using Point = std::array<double, 2>;
using Polygon = std::vector<Point>;
using Rgb = std::array<double, 3>;

// The axis-aligned rectangle [x0, x1] x [y0, y1] as a polygon (counter-clockwise).
Polygon Rect(double x0, double y0, double x1, double y1);

struct MaterialOverride {
  std::string name;  // a built-in material's name
  Rgb color{};
  double color_jitter = 0.05;
};

struct NoiseSpec {
  double amplitude_m = 0.0;
  double wavelength_m = 20.0;
  int octaves = 3;
  double persistence = 0.5;
};

struct RampSpec {
  Point start{};
  double heading_deg = 0.0;
  double length_m = 10.0;
  double width_m = 4.0;
  double slope_deg = 0.0;
  bool plateau = true;
};

struct RegionSpec {
  std::string material;
  Polygon polygon;
};

struct PatchSpec {
  std::string name;
  bool passable = true;
  std::string material;  // tall_grass, brush, ...
  Polygon polygon;
  double blade_height_m = 0.8;
  double density_per_m2 = 250.0;
};

enum class ObstacleKind { kFence, kTree, kRock, kBale };

struct ObstacleSpec {
  ObstacleKind kind = ObstacleKind::kRock;
  std::string name;
  Point position{};  // tree, rock, bale
  double yaw_deg = 0.0;
  Point from{}, to{};  // fence
  double height_m = 1.0;  // fence
  std::array<double, 3> size{};  // rock, bale
  double trunk_diameter_m = 0.4, trunk_height_m = 3.0, canopy_radius_m = 2.5;  // tree
};

struct CourseSpec {
  Point start{};
  double start_yaw_deg = 0.0;
  Point goal{};
  double goal_tolerance_m = 1.5;
  double time_limit_s = 600.0;
  double sun_azimuth_deg = 137.5;
  double sun_elevation_deg = 51.6;
  int seed = 1;
};

struct WorldSpec {
  std::string name;
  std::string description;
  std::vector<MaterialOverride> materials;
  Point min{}, max{};
  double resolution_m = 0.2;
  std::string base_material = "field_grass";
  NoiseSpec noise;
  std::vector<RampSpec> ramps;
  std::vector<RegionSpec> regions;
  std::vector<PatchSpec> vegetation;
  std::vector<ObstacleSpec> obstacles;
  CourseSpec course;
};

}  // namespace lagr::generate
