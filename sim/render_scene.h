// RenderScene: the CPU-side geometry the renderer uploads once, built from the
// same World and Heightfield as the physics, with no GL in it (so it can be
// tested alone).
//
//  - Terrain: the heightfield's own vertices, cut into square chunks; each chunk
//    has index lists at several levels of detail (every 1st, 2nd, 4th ... vertex)
//    plus skirts hanging below its border, which hide the cracks where chunks of
//    different detail meet. The renderer culls chunks against the frustum and
//    picks a level from the distance.
//  - Vegetation: one blade instance per stem, placed uniformly at random inside
//    each patch polygon at the file's density (seeded from the world seed and
//    the patch index), heights and lean jittered; blades are grouped into square
//    tiles per patch and shuffled inside each tile, so drawing a tile's first N
//    blades is a uniform thinning (level of detail for distant grass).
//  - Solids: one instance per box/fence/wall/bale, trunk + canopy per tree, a
//    deformed sphere per rock, drawn from a few unit meshes.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "sim/heightfield.h"
#include "sim/world.h"

namespace lagr::sim {

// Material id written into label images where nothing was hit (the sky).
inline constexpr uint16_t kSkyMaterialId = 0xFFFF;

struct TerrainMesh {
  static constexpr int kMaxLods = 6;  // strides 1, 2, 4, 8, 16, 32
  // (x, y, z, nx, ny, nz). Each chunk's level of detail has its own block of
  // vertices (its grid, then skirt copies of its border) and indices local to
  // that block: a draw then makes the GL shade only the vertices it uses
  // (indexed draws process the whole index range).
  std::vector<float> vertices;
  std::vector<uint32_t> indices;
  struct Chunk {
    Eigen::AlignedBox3f box;
    std::array<uint32_t, kMaxLods> first{};  // offset into indices
    std::array<uint32_t, kMaxLods> count{};
    std::array<int32_t, kMaxLods> base_vertex{};
  };
  std::vector<Chunk> chunks;
  int lod_count = 1;
};

// `chunk_cells` cells a side (a power of two); skirts hang `skirt_m` down.
TerrainMesh BuildTerrainMesh(const Heightfield& heightfield, int chunk_cells, double skirt_m);

struct BladeInstance {
  float base[4];   // x, y, ground z, height (m)
  float shape[4];  // yaw of the blade face (rad), lean (0..1), base width (m), 0
  float color[4];  // per-blade colour multiplier (r, g, b), 0
};

struct VegetationTile {
  int patch = 0;  // index into World::vegetation
  uint32_t first = 0;
  uint32_t count = 0;
  Eigen::AlignedBox3f box;
};

struct VegetationScene {
  std::vector<BladeInstance> blades;
  std::vector<VegetationTile> tiles;
  double thinning = 1.0;  // < 1 when max_blades capped the file's densities
};

VegetationScene BuildVegetation(const World& world, const Heightfield& heightfield, double tile_m,
                                int64_t max_blades);

// Base width of one blade or stem of a material (brush stems are broader).
double BladeWidthM(const std::string& texture);

enum class UnitMeshKind : int { kCube = 0, kCylinder, kSphere, kRock0, kRock1, kRock2, kRock3, kCount };

struct UnitMeshes {
  std::vector<float> vertices;  // (x, y, z, nx, ny, nz): x, y in [-0.5, 0.5], z in [0, 1]
  std::vector<uint32_t> indices;
  struct Range {
    uint32_t first_index = 0;
    uint32_t index_count = 0;
    int32_t base_vertex = 0;
  };
  std::array<Range, static_cast<int>(UnitMeshKind::kCount)> ranges;
};

UnitMeshes BuildUnitMeshes(uint64_t seed);

struct SolidInstance {
  float center_yaw[4];  // x, y, base z, yaw (rad)
  float size_layer[4];  // size x, y, z (m), texture layer
  float color[4];       // colour multiplier (r, g, b), 0
  uint32_t label[2];    // material id, TrueClass
};

struct SolidBatch {
  UnitMeshKind mesh = UnitMeshKind::kCube;
  uint32_t first = 0;
  uint32_t count = 0;
};

struct SolidScene {
  std::vector<SolidInstance> instances;  // grouped by mesh
  std::vector<SolidBatch> batches;
};

// `canopy_layer` is the texture layer of tree canopies; canopy pixels are
// labelled `canopy_material_id` (the world's "canopy" material when it has
// one, else the tree's own material).
SolidScene BuildSolids(const World& world, const Heightfield& heightfield, int canopy_layer,
                       std::optional<uint16_t> canopy_material_id = std::nullopt);

}  // namespace lagr::sim
