// Ground truth: the true traversability map of a world, for evaluation, the
// oracle planner mode and report images only (never for the onboard software,
// which must learn what it knows; docs/ARCHITECTURE.md).
//
// TrueMap is a raster of square cells (default 0.2 m, the planner's cost-map
// resolution) over the terrain extent. A cell is OBSTACLE if
//   - a solid's footprint overlaps any part of it (conservative, so a 5 cm
//     fence panel gives an unbroken line of cells),
//   - its centre lies in impassable vegetation, or in a ground region whose
//     material is of class obstacle,
//   - or the terrain slope at its centre exceeds max_slope_deg (25 degrees:
//     beyond what the LAGR vehicle climbs): cause kDrop if the foot of that
//     steep ground (followed down its gradient to where the ground is no
//     steeper) lies more than drop_depth_m below the median height of the
//     20 m square round the cell -- a bank down into a ditch, a cutting's wall
//     -- and kSlope otherwise, a face standing up from its surroundings (a
//     ridge, a hump);
// and GROUND otherwise (passable grass included). Each cell also keeps the id
// of its top material: the solid's, else the vegetation's, else the ground's.
// The renderer labels every ground pixel with its cell's class from this map
// (one truth: sim/render/renderer.h), so labels and map agree on the ground.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sim/world/heightfield.h"
#include "sim/world/world.h"
#include "tools/common/settings.h"

namespace lagr::sim {

struct TrueMapOptions {
  double cell_m = 0.2;
  double max_slope_deg = 25.0;  // steeper ground is not traversable
  double drop_depth_m = 0.3;    // steep ground whose foot lies this far below its surroundings is a drop
  void Validate() const;        // throws ConfigError naming the key and value
  static const Settings<TrueMapOptions>& Declaration();
};

// Why a cell is what it is (for evaluation, reports and debugging; label
// images carry it per pixel too): kSlope is steep ground standing up from its
// surroundings (a face), kDrop steep ground leading down below them (a bank
// of a ditch or cutting).
enum class TrueCause : uint8_t { kGround = 0, kSolid = 1, kVegetation = 2, kMaterial = 3, kSlope = 4, kDrop = 5 };
inline constexpr int kTrueCauseCount = 6;
const char* ToString(TrueCause cause);  // "ground", "solid", "vegetation", "material", "slope", "drop"

class TrueMap {
 public:
  // Rasterizes `world` on `heightfield` (which must have been built from it).
  static TrueMap Build(const World& world, const Heightfield& heightfield, const TrueMapOptions& options = {});

  int width() const { return width_; }    // cells along east
  int height() const { return height_; }  // cells along north
  double cell_m() const { return options_.cell_m; }
  const Eigen::Vector2d& min_m() const { return min_m_; }
  const TrueMapOptions& options() const { return options_; }

  // Cell (i, j) containing (x, y), or nullopt outside the map.
  std::optional<Eigen::Vector2i> CellAt(double x_m, double y_m) const;
  Eigen::Vector2d CellCentre(int i, int j) const;

  // kNone outside the map.
  TrueClass TrueClassAt(double x_m, double y_m) const;
  // The top material's id at (x, y); nullopt outside the map.
  std::optional<uint16_t> MaterialIdAt(double x_m, double y_m) const;

  TrueClass cell_class(int i, int j) const { return classes_[Index(i, j)]; }
  uint16_t cell_material_id(int i, int j) const { return materials_[Index(i, j)]; }
  TrueCause cell_cause(int i, int j) const { return causes_[Index(i, j)]; }

  // Row-major, i along east, j along north (j = 0 is the south edge).
  const std::vector<TrueClass>& classes() const { return classes_; }
  const std::vector<uint16_t>& material_ids() const { return materials_; }

  // Counts every cell (cheap enough for summaries: one pass).
  int64_t CountObstacleCells() const;

 private:
  size_t Index(int i, int j) const { return static_cast<size_t>(j) * static_cast<size_t>(width_) + i; }

  TrueMapOptions options_;
  int width_ = 0;
  int height_ = 0;
  Eigen::Vector2d min_m_ = Eigen::Vector2d::Zero();
  std::vector<TrueClass> classes_;
  std::vector<uint16_t> materials_;
  std::vector<TrueCause> causes_;
};

// The length of the shortest 8-connected path of cell centres from `start_m`
// to `goal_m` through cells that keep `clearance_m` from every OBSTACLE cell
// (obstacles inflated by a disc: with the vehicle's half-width this is a
// configuration-space search for a round robot) and that lie outside every
// polygon in `blocked` (to ask "how long is the way if that side is closed?").
// Dijkstra; nullopt if the goal cannot be reached. For evaluation and for
// checking that course geometry produces its intended behaviour.
std::optional<double> TrueShortestPathLength(const TrueMap& map, const Eigen::Vector2d& start_m,
                                             const Eigen::Vector2d& goal_m, double clearance_m,
                                             const std::vector<Polygon>& blocked = {});

// The map as an RGB PNG, north up, one pixel per cell: GROUND cells in a light
// tint of their material's colour, OBSTACLE cells in a dark shade of it.
std::vector<uint8_t> EncodeTrueMapPng(const TrueMap& map, const World& world);
// The same, written whole with WriteFileAtomically.
void WriteTrueMapPng(const TrueMap& map, const World& world, const std::string& path);

}  // namespace lagr::sim
