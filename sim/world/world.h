// World: the decoded contents of a worlds/*.yaml file, as plain data.
//
// This is the single description from which the physics (sim/physics/physics_world.h),
// the renderer (sim/render/renderer.h) and ground truth (sim/truth/ground_truth.h) are built,
// so all three agree. Coordinates are world frame W: east-north-up metres.
// Angles in the file are degrees (`_deg`), here radians (`_rad`).
// docs/worlds.md documents every key with its unit, default and range.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace lagr::sim {

// The true traversability of a material, as the label images and evaluation see it.
enum class TrueClass : uint8_t { kNone = 0, kGround = 1, kObstacle = 2 };

// A simple polygon in the ground plane (counter-clockwise or clockwise).
struct Polygon {
  std::vector<Eigen::Vector2d> vertices_m;
};

// A named appearance + physical surface. Ground materials, vegetation and solids
// each name one. `texture` selects a procedural texture generator in assets/
// (dirt, road, mown_grass, field_grass, tall_grass, brush, leaf_litter, bark,
// canopy, fence, rock, wall, bale).
struct Material {
  std::string name;
  std::string texture;
  Eigen::Vector3d color_rgb = Eigen::Vector3d(0.5, 0.5, 0.5);  // 0..1, linear-ish sRGB
  double color_jitter = 0.05;     // per-instance colour spread, 0..1
  TrueClass true_class = TrueClass::kGround;
  double friction = 0.8;          // Coulomb coefficient against rubber
  double rolling_resistance = 0.02;  // extra resistance coefficient on this ground
  uint16_t id = 0;                // index into World::materials (label images carry it)
};

// Procedural height: fractal value/Perlin noise, seeded from Course::seed.
struct NoiseSpec {
  double amplitude_m = 0.0;      // peak height of the first octave
  double wavelength_m = 20.0;    // of the first octave
  int octaves = 4;
  double persistence = 0.5;      // amplitude factor per octave
};

// A grayscale PNG heightmap from assets/, stretched over the terrain extent.
struct HeightmapSpec {
  std::string png_path;          // resolved, absolute or relative to the repo
  double height_scale_m = 1.0;   // white = this height, black = 0
};

// A planar ramp added to the height: rises at slope_deg along heading_deg
// inside a rectangle. Used for hills and for the slope-climbing tests.
struct RampSpec {
  Eigen::Vector2d start_m = Eigen::Vector2d::Zero();  // centre of the low edge
  double heading_rad = 0.0;      // direction of ascent, from east CCW
  double length_m = 10.0;
  double width_m = 4.0;
  double slope_rad = 0.0;
  bool plateau = true;           // height stays at the top beyond the ramp's end
};

struct GroundRegion {
  std::string material;          // name in World::materials
  uint16_t material_id = 0;
  Polygon polygon;
};

struct TerrainSpec {
  Eigen::Vector2d min_m = Eigen::Vector2d(-50, -50);  // south-west corner
  Eigen::Vector2d max_m = Eigen::Vector2d(50, 50);    // north-east corner
  double resolution_m = 0.2;
  NoiseSpec noise;                                   // amplitude 0 = flat
  bool has_heightmap = false;
  HeightmapSpec heightmap;
  std::vector<RampSpec> ramps;
  std::string base_material;                         // where no region applies
  uint16_t base_material_id = 0;
  std::vector<GroundRegion> regions;                 // later entries win
};

struct VegetationPatch {
  std::string name;
  Polygon polygon;
  std::string material;          // appearance (tall_grass, brush, ...)
  uint16_t material_id = 0;
  double blade_height_m = 0.6;
  double density_per_m2 = 200.0; // blades (or stems) per square metre
  Eigen::Vector3d color_rgb = Eigen::Vector3d(0.4, 0.5, 0.2);
  double color_jitter = 0.08;
  bool passable = true;          // true: drag only, GROUND in truth; false: blocks, OBSTACLE
  double drag_coefficient = 1.0; // scales the resistance of passable vegetation
};

enum class SolidKind : uint8_t { kBox, kFence, kWall, kBale, kTree, kRock };

// A static solid obstacle standing on the terrain. For a tree, size_m is
// (trunk diameter, trunk diameter, trunk height) and canopy_radius_m is set;
// for a rock, size_m is its three diameters; for a fence or wall, (length,
// thickness, height) with yaw along its length.
struct SolidObstacle {
  std::string name;
  SolidKind kind = SolidKind::kBox;
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();  // centre in the ground plane
  double yaw_rad = 0.0;
  Eigen::Vector3d size_m = Eigen::Vector3d(1, 1, 1);
  double canopy_radius_m = 0.0;  // trees only
  std::string material;
  uint16_t material_id = 0;
  std::string canopy_material;   // trees only (default "canopy")
  uint16_t canopy_material_id = 0;
};

// The light of the scene (sim/render/renderer.h): a sun, the sky's diffuse
// light, and whether what stands casts shadows. The defaults are the look of
// worlds that predate sky and shadow keys.
struct Lighting {
  double sun_azimuth_rad = 2.4;    // direction to the sun, from east, CCW
  double sun_elevation_rad = 0.9;  // above the horizon
  double sky_brightness = 1.0;     // scales the sky's (ambient) light
  // 0 clear .. 1 overcast: the share of the sun's direct light the clouds
  // scatter into the sky's diffuse light (weaker, softer shadows).
  double overcast = 0.0;
  Eigen::Vector3d sky_color_rgb = Eigen::Vector3d::Ones();  // tint of the sky's light on surfaces
  bool shadows = false;            // everything that stands casts a shadow of the sun

  // Unit vector toward the sun, world frame (x east, y north, z up).
  Eigen::Vector3d sun_dir_W() const;
  bool operator==(const Lighting&) const = default;
};

struct Course {
  Eigen::Vector2d start_m = Eigen::Vector2d::Zero();
  double start_yaw_rad = 0.0;
  Eigen::Vector2d goal_m = Eigen::Vector2d(10, 0);
  double goal_tolerance_m = 1.5;
  double time_limit_s = 600.0;
  double origin_latitude_deg = 39.1357;   // NIST Gaithersburg
  double origin_longitude_deg = -77.2165;
  Lighting lighting;
  // course.lighting: run k's light is entry k - 1 (the last entry for later
  // runs); empty: every run has `lighting`.
  std::vector<Lighting> run_lighting;
  uint64_t seed = 1;

  // The light of run `run` (1-based).
  const Lighting& LightingOfRun(int run) const;
};

struct World {
  std::string name;
  std::string source_path;       // the YAML file it came from
  std::string description;
  std::vector<Material> materials;  // materials[i].id == i
  TerrainSpec terrain;
  std::vector<VegetationPatch> vegetation;
  std::vector<SolidObstacle> solids;
  Course course;

  // Index of the named material; throws std::out_of_range if absent.
  const Material& material(const std::string& name) const;
};

}  // namespace lagr::sim
