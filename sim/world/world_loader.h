// Loading and validating worlds/*.yaml (see docs/worlds.md for every key).
//
// A bad world fails here, before anything is built, with a ConfigError naming
// the file, the line and the key: unknown key, wrong type, value out of range,
// missing asset, polygon outside the terrain or self-intersecting, unknown
// material, start or goal inside an obstacle.
#pragma once

#include <string>
#include <vector>

#include "sim/world/world.h"

namespace lagr::sim {

// Reads and validates a world file. Relative asset paths are resolved against
// the repository's assets/ folder, then against the world file's folder.
World LoadWorld(const std::string& path);

// The same from YAML text (tests, documentation examples); `file` names it in errors.
World LoadWorldFromString(const std::string& yaml_text, const std::string& file);

// Resolves a world argument as the `lagr` program takes it: a path to a file, or
// a bare name such as "barrier" meaning worlds/barrier.yaml in the repository.
std::string ResolveWorldPath(const std::string& name_or_path);

// The materials every world has without declaring them (dirt, road, mown_grass,
// field_grass, leaf_litter, tall_grass, brush, bark, canopy, fence, rock, wall,
// bale), in this order with ids 0, 1, ...; a world's `materials:` entries
// override them by name or append new ones.
const std::vector<Material>& BuiltinMaterials();

// The texture generators a material may name (sim/render/procedural_texture.h).
const std::vector<std::string>& WorldTextureNames();

// Limits on what a world may hold (docs/worlds.md "Limits"), checked as the
// file is decoded, before the work they bound: no world in reach of them takes
// long to load, build or render, and a runaway generator fails at once, naming
// the list that is too long. The file itself may have at most
// YamlMap::kMaxFileBytes (4 MiB).
struct WorldLimits {
  static constexpr int kPolygonPoints = 10000;   // points in one region or vegetation polygon
  static constexpr int kRegions = 256;           // terrain.regions
  static constexpr int kVegetationPatches = 256;
  static constexpr int kObstacles = 10000;       // obstacles entries, and solids in all (one per panel of a path)
  static constexpr int kRamps = 64;              // terrain.ramps; each adds to every grid vertex
  static constexpr int kMaterials = 128;         // materials entries (each a texture layer)
  static constexpr double kGridVertices = 4.1e6; // terrain vertices: (cells + 1) in x times in y
};

// Start and goal must keep this clearance from every solid footprint and every
// impassable vegetation patch: the vehicle's half-width (0.35 m) plus 0.1 m.
inline constexpr double kStartGoalClearance_m = 0.45;

}  // namespace lagr::sim
