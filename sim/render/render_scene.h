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
//  - Vegetation cores: an impassable patch so dense that its blades are opaque
//    a short way in draws only the blades of a band along its boundary; the
//    rest of it is an opaque "core" of boxes (the patch's material and label,
//    a little under the blades' height) that hides what the dropped interior
//    blades would have hidden. Rule (VegetationCoreHeightM): the core top is the
//    highest height z at which light crossing the band horizontally keeps at
//    most `max_transmission`, exp(-lambda(z) * band_m) <= max_transmission,
//    with lambda(z) = density x mean projected blade width at z (Beer-Lambert on
//    the blades' own height, lean, taper and width distributions). A blade is
//    dropped exactly when its base stands on a core box; core boxes are whole
//    raster cells whose every point is at least band_m inside the polygon.
//    The tops of a seeded `interior_fraction` of the interior blades stay (only
//    their part above the core, broadened by interior_fraction^-1/2), so the
//    brush's ragged top edge over the core stays as dense as before.
//  - Solids: one instance per box/fence/wall/bale, trunk + canopy per tree, a
//    deformed sphere per rock, drawn from a few unit meshes.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "sim/truth/ground_truth.h"
#include "sim/world/heightfield.h"
#include "sim/world/world.h"
#include "tools/common/settings.h"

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
  float shape[4];  // yaw of the blade face (rad), lean (0..1), base width (m), first blade parameter t drawn
                   // (0, or for an interior blade over a core the t just under the core top)
  float color[4];  // per-blade colour multiplier (r, g, b), 0
};

struct VegetationTile {
  int patch = 0;  // index into World::vegetation
  bool cored = false;  // the patch has an opaque core (its own level-of-detail distance)
  uint32_t first = 0;
  uint32_t count = 0;
  Eigen::AlignedBox3f box;
};

// One box of a patch's opaque core: footprint, ground-level base and top (m).
struct VegetationCoreBox {
  int patch = 0;
  Eigen::Vector2d min_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d max_m = Eigen::Vector2d::Zero();
  double base_z_m = 0;  // below the lowest ground under the footprint
  double top_z_m = 0;   // lowest ground under the footprint + the core height
};

struct VegetationCoreOptions {
  bool enabled = true;
  double band_m = 0.25;             // blades within this of the patch boundary are always drawn
  double max_transmission = 0.3;  // the band may let through at most this below the core top
  double min_height_m = 0.3;       // a lower core is not worth it: no core
  double cell_m = 0.1;             // footprint raster of the core
  double max_box_m = 2.0;          // box side cap, so its flat top follows the terrain
  double interior_fraction = 0.1;  // share of interior blades whose tops are still drawn (0..1)
  double tile_m = 2.0;             // blade tile side of a cored patch (finer distance thinning)

  // Throws ConfigError naming the key and value.
  void Validate() const;
  static const Settings<VegetationCoreOptions>& Declaration();
};

struct VegetationScene {
  std::vector<BladeInstance> blades;
  std::vector<VegetationTile> tiles;
  std::vector<VegetationCoreBox> cores;
  std::vector<double> core_height_m;  // per patch, 0 where the patch has no core
  int64_t blades_dropped = 0;         // interior blades standing on a core, not drawn
  int64_t interior_tops = 0;          // interior blades of which only the top is drawn
  double thinning = 1.0;  // < 1 when max_blades capped the file's densities
};

VegetationScene BuildVegetation(const World& world, const Heightfield& heightfield, double tile_m,
                                int64_t max_blades, const VegetationCoreOptions& cores = {});

// Base width of one blade or stem of a material (brush stems are broader).
double BladeWidthM(const std::string& texture);

// Mean optical depth per metre (1/m) of a horizontal ray at height z_m above
// the ground through blades of this density, base width and nominal height,
// averaged over the blades' height, lean, width jitter and yaw exactly as
// BuildVegetation and the blade shader draw them.
double VegetationOpticalDepthPerM(double density_per_m2, double width_m, double blade_height_m, double z_m);

// The core height of a patch by the rule above, or 0 when it gets no core
// (passable, too sparse, or the rule's height is under min_height_m).
double VegetationCoreHeightM(const VegetationPatch& patch, double width_m, double thinning,
                             const VegetationCoreOptions& options);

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

// A label image's second channel: the true class in bits 0-1 and its cause
// (TrueCause) above them, as the label target stores it (Renderer unpacks).
inline uint32_t PackTrueLabel(TrueClass cls, TrueCause cause) {
  return static_cast<uint32_t>(cls) | (static_cast<uint32_t>(cause) << 2);
}
inline TrueClass TrueClassOfLabel(uint32_t packed) { return static_cast<TrueClass>(packed & 3u); }
inline TrueCause TrueCauseOfLabel(uint32_t packed) { return static_cast<TrueCause>(packed >> 2); }

struct SolidInstance {
  float center_yaw[4];  // x, y, base z, yaw (rad)
  float size_layer[4];  // size x, y, z (m), texture layer
  float color[4];       // colour multiplier (r, g, b); [3] > 0 marks a vegetation
                        // core and is its top's height as a share of the blade height
  uint32_t label[2];    // material id, PackTrueLabel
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

// Appends the vegetation cores as one more batch of cubes, shaded like the
// patch's blades and labelled with its material and class.
void AppendVegetationCores(const World& world, const VegetationScene& vegetation, SolidScene& solids);

}  // namespace lagr::sim
