#include "sim/render/render_scene.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <stdexcept>
#include <string>

#include "sim/world/polygon.h"
#include "sim/world/polygon_index.h"
#include "sim/render/procedural_texture.h"

namespace lagr::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

void PushVertex(std::vector<float>& v, const Eigen::Vector3f& p, const Eigen::Vector3f& n) {
  v.insert(v.end(), {p.x(), p.y(), p.z(), n.x(), n.y(), n.z()});
}

}  // namespace

TerrainMesh BuildTerrainMesh(const Heightfield& hf, int chunk_cells, double skirt_m) {
  if (chunk_cells < 1 || (chunk_cells & (chunk_cells - 1)) != 0) {
    throw std::invalid_argument("terrain chunk_cells must be a power of two");
  }
  TerrainMesh mesh;
  const int nx = hf.nx(), ny = hf.ny();
  const double res = hf.resolution_m();
  auto position = [&](int i, int j) -> Eigen::Vector3f {
    return Eigen::Vector3f(static_cast<float>(hf.min_m().x() + i * res), static_cast<float>(hf.min_m().y() + j * res),
                           hf.vertex_height_m(i, j));
  };
  // Central differences on the vertex grid: the same normal at every level.
  auto normal = [&](int i, int j) -> Eigen::Vector3f {
    const int i0 = std::max(i - 1, 0), i1 = std::min(i + 1, nx - 1);
    const int j0 = std::max(j - 1, 0), j1 = std::min(j + 1, ny - 1);
    const double dzdx = (hf.vertex_height_m(i1, j) - hf.vertex_height_m(i0, j)) / (std::max(1, i1 - i0) * res);
    const double dzdy = (hf.vertex_height_m(i, j1) - hf.vertex_height_m(i, j0)) / (std::max(1, j1 - j0) * res);
    return Eigen::Vector3d(-dzdx, -dzdy, 1.0).normalized().cast<float>();
  };
  int lods = 1;
  while (lods < TerrainMesh::kMaxLods && (1 << lods) <= chunk_cells) ++lods;
  mesh.lod_count = lods;
  for (int cj = 0; cj < ny - 1; cj += chunk_cells) {
    for (int ci = 0; ci < nx - 1; ci += chunk_cells) {
      TerrainMesh::Chunk chunk;
      const int ie = std::min(ci + chunk_cells, nx - 1), je = std::min(cj + chunk_cells, ny - 1);
      for (int j = cj; j <= je; ++j) {
        for (int i = ci; i <= ie; ++i) chunk.box.extend(position(i, j));
      }
      chunk.box.extend(chunk.box.min() - Eigen::Vector3f(0, 0, static_cast<float>(skirt_m)));
      for (int lod = 0; lod < lods; ++lod) {
        const int s = 1 << lod;
        // Grid lines at this stride, always including the chunk's last line.
        std::vector<int> xs, ys;
        for (int i = ci; i < ie; i += s) xs.push_back(i);
        xs.push_back(ie);
        for (int j = cj; j < je; j += s) ys.push_back(j);
        ys.push_back(je);
        const uint32_t cols = static_cast<uint32_t>(xs.size()), rows = static_cast<uint32_t>(ys.size());
        chunk.base_vertex[lod] = static_cast<int32_t>(mesh.vertices.size() / 6);
        chunk.first[lod] = static_cast<uint32_t>(mesh.indices.size());
        for (int j : ys) {
          for (int i : xs) PushVertex(mesh.vertices, position(i, j), normal(i, j));
        }
        auto grid = [cols](uint32_t a, uint32_t b) { return b * cols + a; };
        for (uint32_t b = 0; b + 1 < rows; ++b) {
          for (uint32_t a = 0; a + 1 < cols; ++a) {
            const uint32_t v00 = grid(a, b), v10 = grid(a + 1, b), v01 = grid(a, b + 1), v11 = grid(a + 1, b + 1);
            mesh.indices.insert(mesh.indices.end(), {v00, v10, v11, v00, v11, v01});
          }
        }
        // Skirts: each border vertex gets a copy skirt_m lower; a quad hangs
        // between consecutive border vertices (culling is off, so one winding).
        std::vector<uint32_t> border;
        for (uint32_t a = 0; a < cols; ++a) border.push_back(grid(a, 0));
        for (uint32_t b = 1; b < rows; ++b) border.push_back(grid(cols - 1, b));
        for (int a = static_cast<int>(cols) - 2; a >= 0; --a) border.push_back(grid(static_cast<uint32_t>(a), rows - 1));
        for (int b = static_cast<int>(rows) - 2; b >= 0; --b) border.push_back(grid(0, static_cast<uint32_t>(b)));
        const uint32_t low0 = static_cast<uint32_t>(mesh.vertices.size() / 6) - static_cast<uint32_t>(chunk.base_vertex[lod]);
        for (uint32_t k = 0; k < border.size(); ++k) {
          const float* v = &mesh.vertices[(static_cast<size_t>(chunk.base_vertex[lod]) + border[k]) * 6];
          const Eigen::Vector3f p(v[0], v[1], v[2] - static_cast<float>(skirt_m)), n(v[3], v[4], v[5]);
          PushVertex(mesh.vertices, p, n);
        }
        for (uint32_t k = 0; k + 1 < border.size(); ++k) {
          const uint32_t a = border[k], b = border[k + 1], la = low0 + k, lb = low0 + k + 1;
          mesh.indices.insert(mesh.indices.end(), {a, b, lb, a, lb, la});
        }
        chunk.count[lod] = static_cast<uint32_t>(mesh.indices.size()) - chunk.first[lod];
      }
      mesh.chunks.push_back(chunk);
    }
  }
  return mesh;
}

double BladeWidthM(const std::string& texture) {
  if (texture == "brush") return 0.05;
  if (texture == "canopy" || texture == "leaf_litter") return 0.04;
  return 0.015;
}

const Settings<VegetationCoreOptions>& VegetationCoreOptions::Declaration() {
  using O = VegetationCoreOptions;
  static const Settings<O> s = [] {
    const Range pos = Range::Positive();
    Settings<O> s("renderer.vegetation_cores", "dense impassable patches: a band of blades round an opaque core");
    s.Field("enabled", &O::enabled, "give dense impassable patches an opaque core");
    s.Field("band_m", &O::band_m, pos, "m", "blades within this of the patch boundary are always drawn");
    s.Field("max_transmission", &O::max_transmission, Range{0.0, 1.0, true, true}, "",
            "the band may let through at most this below the core top");
    s.Field("min_height_m", &O::min_height_m, Range::NonNegative(), "m", "a lower core is not worth it: no core");
    s.Field("cell_m", &O::cell_m, pos, "m", "footprint raster of the core");
    s.Field("max_box_m", &O::max_box_m, pos, "m",
            "box side cap, so its flat top follows the terrain; at least `cell_m`");
    s.Field("interior_fraction", &O::interior_fraction, Range::Closed(0, 1), "",
            "share of interior blades whose tops are still drawn");
    s.Field("tile_m", &O::tile_m, pos, "m", "blade tile side of a cored patch (finer distance thinning)");
    s.Rules([](const O& o, const SettingsRules& r) {
      r.Require(o.max_box_m >= o.cell_m, fmt::format("max_box_m ({}) must be at least cell_m ({})", o.max_box_m,
                                                     o.cell_m));
    });
    return s;
  }();
  return s;
}

void VegetationCoreOptions::Validate() const { Declaration().Validate(*this); }

double VegetationOpticalDepthPerM(double density_per_m2, double width_m, double blade_height_m, double z_m) {
  // The draws of BuildVegetation and the blade shader: height h = H (0.65 + 0.5 u),
  // lean 0.1 + 0.5 u, width w (0.7 + 0.6 u) (mean w), half width at blade
  // parameter t of 0.5 w (1 - 0.85 t), height at t of h t (1 - 0.3 lean^2 t);
  // a face of random yaw shows 2/pi of its width on average. Midpoint rule.
  constexpr int kHeights = 64, kLeans = 16;
  double sum = 0;
  for (int i = 0; i < kHeights; ++i) {
    const double h = blade_height_m * (0.65 + 0.5 * (i + 0.5) / kHeights);
    for (int j = 0; j < kLeans; ++j) {
      const double lean = 0.1 + 0.5 * (j + 0.5) / kLeans;
      const double a = 0.3 * lean * lean;  // z(t) = h (t - a t^2), rising on [0, 1]
      if (z_m >= h * (1 - a)) continue;
      const double t = z_m <= 0 ? 0.0 : (1 - std::sqrt(1 - 4 * a * z_m / h)) / (2 * a);
      sum += width_m * (1 - 0.85 * t);
    }
  }
  return density_per_m2 * (2 / kPi) * sum / (kHeights * kLeans);
}

double VegetationCoreHeightM(const VegetationPatch& patch, double width_m, double thinning,
                             const VegetationCoreOptions& options) {
  if (!options.enabled || patch.passable) return 0;
  // Optical depth falls with height (fewer, narrower blades): the core top is
  // the last height, going up in 1 cm steps, at which the band is still opaque.
  const double needed = -std::log(options.max_transmission);
  const double density = patch.density_per_m2 * thinning;
  double top = 0;
  for (double z = 0.01; z < 1.2 * patch.blade_height_m; z += 0.01) {
    if (VegetationOpticalDepthPerM(density, width_m, patch.blade_height_m, z) * options.band_m < needed) break;
    top = z;
  }
  return top >= options.min_height_m ? top : 0.0;
}

namespace {

// Core raster of one patch: cells of `cell_m` from the bounding box's corner;
// a cell is core when all of it is at least band_m inside the polygon (its
// centre inside and at least band_m + half a diagonal from the boundary).
struct CoreRaster {
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();
  double cell_m = 1;
  int nx = 0, ny = 0;
  std::vector<uint8_t> core;
  bool Contains(const Eigen::Vector2d& p) const {
    const int i = static_cast<int>(std::floor((p.x() - origin.x()) / cell_m));
    const int j = static_cast<int>(std::floor((p.y() - origin.y()) / cell_m));
    return i >= 0 && j >= 0 && i < nx && j < ny && core[static_cast<size_t>(j) * nx + i] != 0;
  }
};

CoreRaster RasterizeCore(const Polygon& polygon, const VegetationCoreOptions& options) {
  CoreRaster r;
  const Box2 box = BoundingBox(polygon);
  r.origin = box.min_m;
  r.cell_m = options.cell_m;
  r.nx = static_cast<int>(std::ceil((box.max_m.x() - box.min_m.x()) / r.cell_m));
  r.ny = static_cast<int>(std::ceil((box.max_m.y() - box.min_m.y()) / r.cell_m));
  r.core.assign(static_cast<size_t>(r.nx) * r.ny, 0);
  const double clearance = options.band_m + 0.5 * std::sqrt(2.0) * r.cell_m;
  auto centre = [&](int i, int j) -> Eigen::Vector2d { return r.origin + r.cell_m * Eigen::Vector2d(i + 0.5, j + 0.5); };
  // Cells whose centre is nearer than `clearance` to the boundary, edge by edge
  // over the cells around each edge (a cell or more of margin): the same test
  // as DistanceToBoundary(c) < clearance, without measuring every cell against
  // every edge.
  std::vector<uint8_t> near(r.core.size(), 0);
  const auto& v = polygon.vertices_m;
  for (size_t k = 0; k < v.size(); ++k) {
    const Eigen::Vector2d& a = v[k];
    const Eigen::Vector2d& b = v[(k + 1) % v.size()];
    auto cells = [&](double lo_m, double hi_m, double origin_m, int count, int& first, int& last) {
      first = std::max(0, static_cast<int>(std::floor((lo_m - clearance - origin_m) / r.cell_m)) - 1);
      last = std::min(count - 1, static_cast<int>(std::ceil((hi_m + clearance - origin_m) / r.cell_m)) + 1);
    };
    int i0, i1, j0, j1;
    cells(std::min(a.x(), b.x()), std::max(a.x(), b.x()), r.origin.x(), r.nx, i0, i1);
    cells(std::min(a.y(), b.y()), std::max(a.y(), b.y()), r.origin.y(), r.ny, j0, j1);
    for (int j = j0; j <= j1; ++j) {
      for (int i = i0; i <= i1; ++i) {
        uint8_t& cell_near = near[static_cast<size_t>(j) * r.nx + i];
        if (cell_near == 0 && DistanceToSegment(centre(i, j), a, b) < clearance) cell_near = 1;
      }
    }
  }
  const PolygonIndex inside(polygon);
  for (int j = 0; j < r.ny; ++j) {
    for (int i = 0; i < r.nx; ++i) {
      const size_t k = static_cast<size_t>(j) * r.nx + i;
      r.core[k] = near[k] == 0 && inside.Contains(centre(i, j)) ? 1 : 0;
    }
  }
  return r;
}

// Greedy rectangles of core cells inside blocks of at most max_box_m a side.
std::vector<VegetationCoreBox> CoreBoxes(const CoreRaster& r, int patch, double core_height_m, const Heightfield& hf,
                                         const VegetationCoreOptions& options) {
  std::vector<VegetationCoreBox> boxes;
  const int block = std::max(1, static_cast<int>(std::floor(options.max_box_m / r.cell_m + 1e-9)));
  std::vector<uint8_t> used(r.core.size(), 0);
  auto free_core = [&](int i, int j) {
    const size_t k = static_cast<size_t>(j) * r.nx + i;
    return r.core[k] != 0 && used[k] == 0;
  };
  for (int j = 0; j < r.ny; ++j) {
    for (int i = 0; i < r.nx; ++i) {
      if (!free_core(i, j)) continue;
      const int bi_end = std::min(r.nx, (i / block + 1) * block), bj_end = std::min(r.ny, (j / block + 1) * block);
      int i1 = i + 1;
      while (i1 < bi_end && free_core(i1, j)) ++i1;
      int j1 = j + 1;
      auto row_free = [&](int jj) {
        for (int ii = i; ii < i1; ++ii) {
          if (!free_core(ii, jj)) return false;
        }
        return true;
      };
      while (j1 < bj_end && row_free(j1)) ++j1;
      for (int jj = j; jj < j1; ++jj) {
        for (int ii = i; ii < i1; ++ii) used[static_cast<size_t>(jj) * r.nx + ii] = 1;
      }
      VegetationCoreBox b;
      b.patch = patch;
      b.min_m = r.origin + r.cell_m * Eigen::Vector2d(i, j);
      b.max_m = r.origin + r.cell_m * Eigen::Vector2d(i1, j1);
      // Lowest ground under the footprint, sampled at the heightfield's spacing.
      const double step = std::max(1e-3, 0.5 * hf.resolution_m());
      double lowest = 1e300;
      for (double y = b.min_m.y();; y = std::min(y + step, b.max_m.y())) {
        for (double x = b.min_m.x();; x = std::min(x + step, b.max_m.x())) {
          lowest = std::min(lowest, hf.HeightAt(x, y));
          if (x >= b.max_m.x()) break;
        }
        if (y >= b.max_m.y()) break;
      }
      b.base_z_m = lowest - 0.05;
      b.top_z_m = lowest + core_height_m;
      boxes.push_back(b);
    }
  }
  return boxes;
}

}  // namespace

VegetationScene BuildVegetation(const World& world, const Heightfield& hf, double tile_m, int64_t max_blades,
                                const VegetationCoreOptions& core_options) {
  core_options.Validate();
  VegetationScene scene;
  double wanted = 0;
  for (const VegetationPatch& p : world.vegetation) wanted += p.density_per_m2 * PolygonArea(p.polygon);
  scene.thinning = wanted > static_cast<double>(max_blades) ? static_cast<double>(max_blades) / wanted : 1.0;
  for (size_t pi = 0; pi < world.vegetation.size(); ++pi) {
    const VegetationPatch& patch = world.vegetation[pi];
    std::mt19937_64 rng(MixSeed(world.course.seed, 0x5EED0000 + pi));
    const Box2 box = BoundingBox(patch.polygon);
    scene.core_height_m.push_back(0.0);
    if (box.empty()) continue;
    const Eigen::Vector2d extent = box.max_m - box.min_m;
    const double candidates = patch.density_per_m2 * scene.thinning * extent.x() * extent.y();
    const int64_t count = static_cast<int64_t>(std::llround(candidates));
    std::uniform_real_distribution<double> ux(box.min_m.x(), box.max_m.x()), uy(box.min_m.y(), box.max_m.y());
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const double width = BladeWidthM(world.materials.at(patch.material_id).texture);
    const double core_height = VegetationCoreHeightM(patch, width, scene.thinning, core_options);
    CoreRaster raster;
    if (core_height > 0) {
      raster = RasterizeCore(patch.polygon, core_options);
      std::vector<VegetationCoreBox> boxes = CoreBoxes(raster, static_cast<int>(pi), core_height, hf, core_options);
      if (!boxes.empty()) {
        scene.core_height_m.back() = core_height;
        scene.cores.insert(scene.cores.end(), boxes.begin(), boxes.end());
      }
    }
    const bool has_core = scene.core_height_m.back() > 0;
    const double patch_tile_m = has_core ? core_options.tile_m : tile_m;
    // Blades bucketed by tile (ordered map: deterministic iteration).
    std::map<std::pair<int, int>, std::vector<BladeInstance>> tiles;
    const PolygonIndex inside(patch.polygon);
    for (int64_t k = 0; k < count; ++k) {
      // One draw a statement, y first: the order in which a call's arguments
      // are evaluated is the compiler's choice (gcc's last first, clang's first
      // first), and what is drawn must not depend on the compiler.
      const double y_m = uy(rng);
      const Eigen::Vector2d p(ux(rng), y_m);
      // Draw every random number for every candidate, so placement does not
      // depend on which candidates fall inside (or on a core).
      const double h = patch.blade_height_m * (0.65 + 0.5 * unit(rng));
      const double yaw = 2 * kPi * unit(rng);
      const double lean = 0.1 + 0.5 * unit(rng);
      std::mt19937_64 jitter_rng(rng());
      if (!inside.Contains(p)) continue;
      const Eigen::Vector3f jitter = JitterMultiplier(patch.color_jitter, jitter_rng);
      const double blade_width = width * (0.7 + 0.6 * unit(jitter_rng));
      float t_start = 0.0f, width_scale = 1.0f;
      if (has_core && raster.Contains(p)) {
        // Keep the top of a seeded share, from 5 cm under the core top.
        const double z0 = scene.core_height_m.back() - 0.05, a = 0.3 * lean * lean;
        if (unit(jitter_rng) >= core_options.interior_fraction || z0 >= h * (1 - a)) {
          ++scene.blades_dropped;
          continue;
        }
        t_start = static_cast<float>(z0 <= 0 ? 0.0 : (1 - std::sqrt(1 - 4 * a * z0 / h)) / (2 * a));
        width_scale = static_cast<float>(1 / std::sqrt(core_options.interior_fraction));
        ++scene.interior_tops;
      }
      BladeInstance b{};
      b.base[0] = static_cast<float>(p.x());
      b.base[1] = static_cast<float>(p.y());
      b.base[2] = static_cast<float>(hf.HeightAt(p.x(), p.y()));
      b.base[3] = static_cast<float>(h);
      b.shape[0] = static_cast<float>(yaw);
      b.shape[1] = static_cast<float>(lean);
      b.shape[2] = static_cast<float>(blade_width) * width_scale;
      b.shape[3] = t_start;
      b.color[0] = jitter.x();
      b.color[1] = jitter.y();
      b.color[2] = jitter.z();
      tiles[{static_cast<int>(std::floor(p.x() / patch_tile_m)), static_cast<int>(std::floor(p.y() / patch_tile_m))}]
          .push_back(b);
    }
    for (auto& [key, blades] : tiles) {
      std::shuffle(blades.begin(), blades.end(), rng);  // first N = uniform thinning
      VegetationTile tile;
      tile.patch = static_cast<int>(pi);
      tile.cored = has_core;
      tile.first = static_cast<uint32_t>(scene.blades.size());
      tile.count = static_cast<uint32_t>(blades.size());
      for (const BladeInstance& b : blades) {
        const float r = b.base[3] * 0.6f + 0.05f;  // lean reach plus half width
        tile.box.extend(Eigen::Vector3f(b.base[0] - r, b.base[1] - r, b.base[2]));
        tile.box.extend(Eigen::Vector3f(b.base[0] + r, b.base[1] + r, b.base[2] + b.base[3]));
      }
      scene.blades.insert(scene.blades.end(), blades.begin(), blades.end());
      scene.tiles.push_back(tile);
    }
  }
  return scene;
}

namespace {

void AddCube(UnitMeshes& m) {
  const int base = static_cast<int>(m.vertices.size() / 6);
  const Eigen::Vector3f normals[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (int f = 0; f < 6; ++f) {
    const Eigen::Vector3f n = normals[f];
    Eigen::Vector3f u = std::abs(n.z()) > 0.5f ? Eigen::Vector3f(1, 0, 0) : Eigen::Vector3f(0, 0, 1);
    const Eigen::Vector3f v = n.cross(u);
    for (int c = 0; c < 4; ++c) {
      const float su = (c == 1 || c == 2) ? 0.5f : -0.5f, sv = (c >= 2) ? 0.5f : -0.5f;
      Eigen::Vector3f p = 0.5f * n + su * u + sv * v + Eigen::Vector3f(0, 0, 0.5f);
      PushVertex(m.vertices, p, n);
    }
    const uint32_t o = static_cast<uint32_t>(f * 4);
    m.indices.insert(m.indices.end(), {o, o + 1, o + 2, o, o + 2, o + 3});
  }
  (void)base;
}

void AddCylinder(UnitMeshes& m, int segments) {
  for (int s = 0; s <= segments; ++s) {
    const float a = static_cast<float>(2 * kPi * s / segments);
    const Eigen::Vector3f n(std::cos(a), std::sin(a), 0);
    PushVertex(m.vertices, Eigen::Vector3f(0.5f * n.x(), 0.5f * n.y(), 0), n);
    PushVertex(m.vertices, Eigen::Vector3f(0.5f * n.x(), 0.5f * n.y(), 1), n);
  }
  for (uint32_t s = 0; s < static_cast<uint32_t>(segments); ++s) {
    const uint32_t a = 2 * s, b = 2 * s + 1, c = 2 * s + 2, d = 2 * s + 3;
    m.indices.insert(m.indices.end(), {a, c, d, a, d, b});
  }
  const uint32_t top = static_cast<uint32_t>(m.vertices.size() / 6);
  PushVertex(m.vertices, Eigen::Vector3f(0, 0, 1), Eigen::Vector3f(0, 0, 1));
  for (int s = 0; s <= segments; ++s) {
    const float a = static_cast<float>(2 * kPi * s / segments);
    PushVertex(m.vertices, Eigen::Vector3f(0.5f * std::cos(a), 0.5f * std::sin(a), 1), Eigen::Vector3f(0, 0, 1));
  }
  for (uint32_t s = 0; s < static_cast<uint32_t>(segments); ++s) m.indices.insert(m.indices.end(), {top, top + 1 + s, top + 2 + s});
}

// A unit sphere (centre (0, 0, 0.5), radius 0.5) from a subdivided octahedron;
// `bumps` > 0 deforms the radius with seeded low-frequency noise (rocks).
void AddSphere(UnitMeshes& m, int subdivisions, double bumps, uint64_t seed) {
  std::vector<Eigen::Vector3f> verts = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  std::vector<std::array<uint32_t, 3>> tris = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                                               {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  for (int s = 0; s < subdivisions; ++s) {
    std::map<std::pair<uint32_t, uint32_t>, uint32_t> mid;
    auto midpoint = [&](uint32_t a, uint32_t b) {
      auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      verts.push_back((verts[a] + verts[b]).normalized());
      return mid[key] = static_cast<uint32_t>(verts.size() - 1);
    };
    std::vector<std::array<uint32_t, 3>> next;
    for (const auto& t : tris) {
      const uint32_t ab = midpoint(t[0], t[1]), bc = midpoint(t[1], t[2]), ca = midpoint(t[2], t[0]);
      next.push_back({t[0], ab, ca});
      next.push_back({ab, t[1], bc});
      next.push_back({ca, bc, t[2]});
      next.push_back({ab, bc, ca});
    }
    tris = std::move(next);
  }
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> u(-1, 1);
  Eigen::Vector3f lobes[4];
  float lobe_amp[4];
  for (int k = 0; k < 4; ++k) {
    const float z = u(rng), y = u(rng), x = u(rng);  // one draw at a time, as for the blades
    lobes[k] = Eigen::Vector3f(x, y, z).normalized();
    lobe_amp[k] = static_cast<float>(bumps) * u(rng);
  }
  std::vector<Eigen::Vector3f> pos(verts.size());
  for (size_t i = 0; i < verts.size(); ++i) {
    float r = 1.0f;
    for (int k = 0; k < 4; ++k) r += lobe_amp[k] * std::pow(std::max(0.0f, verts[i].dot(lobes[k])), 2.0f);
    pos[i] = verts[i] * r;
  }
  // Normalise to the unit box, then flat normals per face (rocks look faceted).
  Eigen::AlignedBox3f box;
  for (const auto& p : pos) box.extend(p);
  for (auto& p : pos) {
    p = (p - box.min()).cwiseQuotient(box.sizes()) - Eigen::Vector3f(0.5f, 0.5f, 0.0f);
  }
  const bool flat = bumps > 0;
  const uint32_t first = static_cast<uint32_t>(m.vertices.size() / 6);
  if (flat) {
    for (const auto& t : tris) {
      const Eigen::Vector3f n = (pos[t[1]] - pos[t[0]]).cross(pos[t[2]] - pos[t[0]]).normalized();
      const uint32_t o = static_cast<uint32_t>(m.vertices.size() / 6) - first;
      for (int k = 0; k < 3; ++k) PushVertex(m.vertices, pos[t[k]], n);
      m.indices.insert(m.indices.end(), {o, o + 1, o + 2});
    }
  } else {
    for (size_t i = 0; i < pos.size(); ++i) PushVertex(m.vertices, pos[i], verts[i]);
    for (const auto& t : tris) m.indices.insert(m.indices.end(), {t[0], t[1], t[2]});
  }
}

}  // namespace

UnitMeshes BuildUnitMeshes(uint64_t seed) {
  UnitMeshes m;
  for (int k = 0; k < static_cast<int>(UnitMeshKind::kCount); ++k) {
    UnitMeshes::Range& r = m.ranges[k];
    r.first_index = static_cast<uint32_t>(m.indices.size());
    r.base_vertex = static_cast<int32_t>(m.vertices.size() / 6);
    switch (static_cast<UnitMeshKind>(k)) {
      case UnitMeshKind::kCube: AddCube(m); break;
      case UnitMeshKind::kCylinder: AddCylinder(m, 20); break;
      case UnitMeshKind::kSphere: AddSphere(m, 3, 0.0, 0); break;
      default: AddSphere(m, 2, 0.35, MixSeed(seed, 0xB0C0 + k)); break;
    }
    r.index_count = static_cast<uint32_t>(m.indices.size()) - r.first_index;
  }
  return m;
}

SolidScene BuildSolids(const World& world, const Heightfield& hf, int canopy_layer,
                       std::optional<uint16_t> canopy_material_id) {
  std::vector<std::vector<SolidInstance>> by_mesh(static_cast<int>(UnitMeshKind::kCount));
  for (size_t si = 0; si < world.solids.size(); ++si) {
    const SolidObstacle& s = world.solids[si];
    const Material& mat = world.materials.at(s.material_id);
    std::mt19937_64 rng(MixSeed(world.course.seed, 0x50110000 + si));
    const Eigen::Vector3f jitter = JitterMultiplier(mat.color_jitter, rng);
    // Stand on the lowest ground under the footprint so nothing floats on slopes.
    const double c = std::cos(s.yaw_rad), sn = std::sin(s.yaw_rad);
    double base_z = hf.HeightAt(s.position_m.x(), s.position_m.y());
    for (int k = 0; k < 4; ++k) {
      const double dx = (k & 1 ? 0.5 : -0.5) * s.size_m.x(), dy = (k & 2 ? 0.5 : -0.5) * s.size_m.y();
      base_z = std::min(base_z, hf.HeightAt(s.position_m.x() + c * dx - sn * dy, s.position_m.y() + sn * dx + c * dy));
    }
    auto make = [&](const Eigen::Vector3d& size, double z, int layer) {
      SolidInstance in{};
      in.center_yaw[0] = static_cast<float>(s.position_m.x());
      in.center_yaw[1] = static_cast<float>(s.position_m.y());
      in.center_yaw[2] = static_cast<float>(z);
      in.center_yaw[3] = static_cast<float>(s.yaw_rad);
      for (int k = 0; k < 3; ++k) in.size_layer[k] = static_cast<float>(size[k]);
      in.size_layer[3] = static_cast<float>(layer);
      for (int k = 0; k < 3; ++k) in.color[k] = jitter[k];
      in.label[0] = s.material_id;
      in.label[1] = PackTrueLabel(TrueClass::kObstacle, TrueCause::kSolid);
      return in;
    };
    switch (s.kind) {
      case SolidKind::kBox:
      case SolidKind::kFence:
      case SolidKind::kWall:
      case SolidKind::kBale:
        by_mesh[static_cast<int>(UnitMeshKind::kCube)].push_back(make(s.size_m, base_z - 0.05, s.material_id));
        by_mesh[static_cast<int>(UnitMeshKind::kCube)].back().size_layer[2] += 0.05f;
        break;
      case SolidKind::kTree: {
        by_mesh[static_cast<int>(UnitMeshKind::kCylinder)].push_back(
            make(Eigen::Vector3d(s.size_m.x(), s.size_m.y(), s.size_m.z() + 0.05), base_z - 0.05, s.material_id));
        if (s.canopy_radius_m > 0) {
          const double r = s.canopy_radius_m;
          by_mesh[static_cast<int>(UnitMeshKind::kSphere)].push_back(
              make(Eigen::Vector3d(2 * r, 2 * r, 1.6 * r), base_z + s.size_m.z() - 0.6 * r, canopy_layer));
          by_mesh[static_cast<int>(UnitMeshKind::kSphere)].back().label[0] = canopy_material_id.value_or(s.material_id);
        }
        break;
      }
      case SolidKind::kRock: {
        const int variant = static_cast<int>(si % 4);
        by_mesh[static_cast<int>(UnitMeshKind::kRock0) + variant].push_back(
            make(s.size_m, base_z - 0.15 * s.size_m.z(), s.material_id));
        break;
      }
    }
  }
  SolidScene scene;
  for (int k = 0; k < static_cast<int>(UnitMeshKind::kCount); ++k) {
    if (by_mesh[k].empty()) continue;
    scene.batches.push_back({static_cast<UnitMeshKind>(k), static_cast<uint32_t>(scene.instances.size()),
                             static_cast<uint32_t>(by_mesh[k].size())});
    scene.instances.insert(scene.instances.end(), by_mesh[k].begin(), by_mesh[k].end());
  }
  return scene;
}

void AppendVegetationCores(const World& world, const VegetationScene& vegetation, SolidScene& solids) {
  if (vegetation.cores.empty()) return;
  SolidBatch batch{UnitMeshKind::kCube, static_cast<uint32_t>(solids.instances.size()),
                   static_cast<uint32_t>(vegetation.cores.size())};
  for (const VegetationCoreBox& b : vegetation.cores) {
    const VegetationPatch& patch = world.vegetation.at(static_cast<size_t>(b.patch));
    SolidInstance in{};
    in.center_yaw[0] = static_cast<float>(0.5 * (b.min_m.x() + b.max_m.x()));
    in.center_yaw[1] = static_cast<float>(0.5 * (b.min_m.y() + b.max_m.y()));
    in.center_yaw[2] = static_cast<float>(b.base_z_m);
    in.size_layer[0] = static_cast<float>(b.max_m.x() - b.min_m.x());
    in.size_layer[1] = static_cast<float>(b.max_m.y() - b.min_m.y());
    in.size_layer[2] = static_cast<float>(b.top_z_m - b.base_z_m);
    in.size_layer[3] = static_cast<float>(patch.material_id);
    in.color[0] = in.color[1] = in.color[2] = 1.0f;
    // The blade parameter t at the core top, for the blades' darkening toward the base.
    const double core_height = vegetation.core_height_m.at(static_cast<size_t>(b.patch));
    in.color[3] = static_cast<float>(std::clamp(core_height / (0.9 * patch.blade_height_m), 0.01, 1.0));
    in.label[0] = patch.material_id;
    in.label[1] = patch.passable ? PackTrueLabel(TrueClass::kGround, TrueCause::kGround)
                                 : PackTrueLabel(TrueClass::kObstacle, TrueCause::kVegetation);
    solids.instances.push_back(in);
  }
  solids.batches.push_back(batch);
}

}  // namespace lagr::sim
