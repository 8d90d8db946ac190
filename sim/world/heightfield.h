// Heightfield: the terrain sampled on a regular grid, built once from a World's
// TerrainSpec (noise + heightmap + ramps). The physics (btHeightfieldTerrainShape),
// the renderer's terrain mesh and ground truth all read this one grid, so they
// agree to the bit. Also holds the ground material of each grid cell.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "sim/world/world.h"

namespace lagr::sim {

class Heightfield {
 public:
  // Samples `world.terrain`; (nx, ny) vertices span [min_m, max_m] inclusive at
  // `resolution_m`. Noise is seeded from world.course.seed. Throws ConfigError
  // naming the world file if the heightmap PNG cannot be read.
  static Heightfield Build(const World& world);

  int nx() const { return nx_; }  // vertices along east
  int ny() const { return ny_; }  // vertices along north
  double resolution_m() const { return resolution_m_; }
  const Eigen::Vector2d& min_m() const { return min_m_; }
  Eigen::Vector2d max_m() const;

  // Vertex height, row-major with i along east: heights()[j * nx + i].
  const std::vector<float>& heights() const { return heights_; }
  float vertex_height_m(int i, int j) const { return heights_[static_cast<size_t>(j) * nx_ + i]; }
  float min_height_m() const { return min_height_m_; }
  float max_height_m() const { return max_height_m_; }

  // Bilinear height at (x, y); outside the grid the edge value is held.
  double HeightAt(double x_m, double y_m) const;
  // Upward unit normal at (x, y) from the bilinear surface.
  Eigen::Vector3d NormalAt(double x_m, double y_m) const;
  // Angle between NormalAt(x, y) and vertical, in radians.
  double SlopeRadAt(double x_m, double y_m) const;
  // Ground material id at (x, y): that of the nearest vertex (regions are
  // rasterized at the vertices: a vertex takes the last region containing it).
  uint16_t MaterialAt(double x_m, double y_m) const;
  const std::vector<uint16_t>& vertex_materials() const { return materials_; }

 private:
  int nx_ = 0;
  int ny_ = 0;
  double resolution_m_ = 0.2;
  Eigen::Vector2d min_m_ = Eigen::Vector2d::Zero();
  std::vector<float> heights_;
  std::vector<uint16_t> materials_;
  float min_height_m_ = 0.0f;
  float max_height_m_ = 0.0f;
};

}  // namespace lagr::sim
