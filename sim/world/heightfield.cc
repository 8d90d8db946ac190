// Heightfield::Build samples, at every grid vertex, the sum of
//   1. seeded fractal noise (sim/world/terrain_noise.h, seed = course.seed),
//   2. an optional grayscale PNG heightmap stretched over the whole extent
//      (image top = north edge, left = west edge; 8- or 16-bit; bilinear),
//   3. planar ramps (each a rectangle rising at slope_deg, optionally holding
//      its top height beyond its end),
// and rasterizes the ground-material regions at the same vertices (base
// material, then each region in file order, later regions win).
#include "sim/world/heightfield.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "sim/world/polygon.h"
#include "sim/world/polygon_index.h"
#include "sim/world/terrain_noise.h"
#include "tools/common/config_error.h"

namespace lagr::sim {
namespace {

// The heightmap as doubles in [0, 1], row 0 = north.
cv::Mat ReadHeightmap(const World& world) {
  const std::string& path = world.terrain.heightmap.png_path;
  cv::Mat raw = cv::imread(path, cv::IMREAD_GRAYSCALE | cv::IMREAD_ANYDEPTH);
  if (raw.empty()) {
    throw ConfigError(fmt::format("{}: terrain.heightmap.png: cannot read heightmap '{}'", world.source_path, path));
  }
  const double scale = raw.depth() == CV_16U ? 1.0 / 65535.0 : raw.depth() == CV_8U ? 1.0 / 255.0 : 1.0;
  cv::Mat out;
  raw.convertTo(out, CV_64F, scale);
  return out;
}

double SampleBilinear(const cv::Mat& img, double col, double row) {
  col = std::clamp(col, 0.0, static_cast<double>(img.cols - 1));
  row = std::clamp(row, 0.0, static_cast<double>(img.rows - 1));
  const int c0 = std::min(static_cast<int>(col), img.cols - 1);
  const int r0 = std::min(static_cast<int>(row), img.rows - 1);
  const int c1 = std::min(c0 + 1, img.cols - 1);
  const int r1 = std::min(r0 + 1, img.rows - 1);
  const double tc = col - c0;
  const double tr = row - r0;
  const double top = img.at<double>(r0, c0) * (1 - tc) + img.at<double>(r0, c1) * tc;
  const double bot = img.at<double>(r1, c0) * (1 - tc) + img.at<double>(r1, c1) * tc;
  return top * (1 - tr) + bot * tr;
}

double RampHeight(const RampSpec& r, const Eigen::Vector2d& p) {
  const Eigen::Vector2d u(std::cos(r.heading_rad), std::sin(r.heading_rad));
  const Eigen::Vector2d d = p - r.start_m;
  const double along = d.dot(u);
  const double across = d.x() * -u.y() + d.y() * u.x();
  if (std::abs(across) > 0.5 * r.width_m || along < 0.0) return 0.0;
  const double rise = std::tan(r.slope_rad);
  if (along <= r.length_m) return along * rise;
  return r.plateau ? r.length_m * rise : 0.0;
}

}  // namespace

Heightfield Heightfield::Build(const World& world) {
  const TerrainSpec& t = world.terrain;
  Heightfield hf;
  hf.resolution_m_ = t.resolution_m;
  hf.min_m_ = t.min_m;
  const Eigen::Vector2d extent = t.max_m - t.min_m;
  hf.nx_ = static_cast<int>(std::llround(extent.x() / t.resolution_m)) + 1;
  hf.ny_ = static_cast<int>(std::llround(extent.y() / t.resolution_m)) + 1;
  if (hf.nx_ < 2 || hf.ny_ < 2) {
    throw ConfigError(fmt::format("{}: terrain: the extent must span at least one cell", world.source_path));
  }
  const size_t count = static_cast<size_t>(hf.nx_) * static_cast<size_t>(hf.ny_);
  hf.heights_.assign(count, 0.0f);
  hf.materials_.assign(count, t.base_material_id);

  const TerrainNoise noise(t.noise, world.course.seed);
  cv::Mat heightmap;
  if (t.has_heightmap) heightmap = ReadHeightmap(world);

  for (int j = 0; j < hf.ny_; ++j) {
    for (int i = 0; i < hf.nx_; ++i) {
      const Eigen::Vector2d p(hf.min_m_.x() + i * hf.resolution_m_, hf.min_m_.y() + j * hf.resolution_m_);
      double h = noise.HeightAt(p.x(), p.y());
      if (!heightmap.empty()) {
        const double col = static_cast<double>(i) / (hf.nx_ - 1) * (heightmap.cols - 1);
        const double row = static_cast<double>(hf.ny_ - 1 - j) / (hf.ny_ - 1) * (heightmap.rows - 1);
        h += t.heightmap.height_scale_m * SampleBilinear(heightmap, col, row);
      }
      for (const RampSpec& r : t.ramps) h += RampHeight(r, p);
      hf.heights_[static_cast<size_t>(j) * hf.nx_ + i] = static_cast<float>(h);
    }
  }

  for (const GroundRegion& region : t.regions) {
    const Box2 box = BoundingBox(region.polygon);
    if (box.empty()) continue;
    const int i0 = std::max(0, static_cast<int>(std::floor((box.min_m.x() - hf.min_m_.x()) / hf.resolution_m_)));
    const int i1 = std::min(hf.nx_ - 1, static_cast<int>(std::ceil((box.max_m.x() - hf.min_m_.x()) / hf.resolution_m_)));
    const int j0 = std::max(0, static_cast<int>(std::floor((box.min_m.y() - hf.min_m_.y()) / hf.resolution_m_)));
    const int j1 = std::min(hf.ny_ - 1, static_cast<int>(std::ceil((box.max_m.y() - hf.min_m_.y()) / hf.resolution_m_)));
    const PolygonIndex inside(region.polygon);
    for (int j = j0; j <= j1; ++j) {
      for (int i = i0; i <= i1; ++i) {
        const Eigen::Vector2d p(hf.min_m_.x() + i * hf.resolution_m_, hf.min_m_.y() + j * hf.resolution_m_);
        if (inside.Contains(p)) hf.materials_[static_cast<size_t>(j) * hf.nx_ + i] = region.material_id;
      }
    }
  }

  const auto [lo, hi] = std::minmax_element(hf.heights_.begin(), hf.heights_.end());
  hf.min_height_m_ = *lo;
  hf.max_height_m_ = *hi;
  return hf;
}

Eigen::Vector2d Heightfield::max_m() const {
  return min_m_ + Eigen::Vector2d((nx_ - 1) * resolution_m_, (ny_ - 1) * resolution_m_);
}

double Heightfield::HeightAt(double x_m, double y_m) const {
  const double gx = std::clamp((x_m - min_m_.x()) / resolution_m_, 0.0, static_cast<double>(nx_ - 1));
  const double gy = std::clamp((y_m - min_m_.y()) / resolution_m_, 0.0, static_cast<double>(ny_ - 1));
  const int i0 = std::min(static_cast<int>(gx), nx_ - 2);
  const int j0 = std::min(static_cast<int>(gy), ny_ - 2);
  const double tx = gx - i0;
  const double ty = gy - j0;
  const double h00 = vertex_height_m(i0, j0);
  const double h10 = vertex_height_m(i0 + 1, j0);
  const double h01 = vertex_height_m(i0, j0 + 1);
  const double h11 = vertex_height_m(i0 + 1, j0 + 1);
  return (h00 * (1 - tx) + h10 * tx) * (1 - ty) + (h01 * (1 - tx) + h11 * tx) * ty;
}

Eigen::Vector3d Heightfield::NormalAt(double x_m, double y_m) const {
  const double gx = std::clamp((x_m - min_m_.x()) / resolution_m_, 0.0, static_cast<double>(nx_ - 1));
  const double gy = std::clamp((y_m - min_m_.y()) / resolution_m_, 0.0, static_cast<double>(ny_ - 1));
  const int i0 = std::min(static_cast<int>(gx), nx_ - 2);
  const int j0 = std::min(static_cast<int>(gy), ny_ - 2);
  const double tx = gx - i0;
  const double ty = gy - j0;
  const double h00 = vertex_height_m(i0, j0);
  const double h10 = vertex_height_m(i0 + 1, j0);
  const double h01 = vertex_height_m(i0, j0 + 1);
  const double h11 = vertex_height_m(i0 + 1, j0 + 1);
  // Partial derivatives of the bilinear patch.
  const double dhdx = ((h10 - h00) * (1 - ty) + (h11 - h01) * ty) / resolution_m_;
  const double dhdy = ((h01 - h00) * (1 - tx) + (h11 - h10) * tx) / resolution_m_;
  return Eigen::Vector3d(-dhdx, -dhdy, 1.0).normalized();
}

double Heightfield::SlopeRadAt(double x_m, double y_m) const {
  return std::acos(std::clamp(NormalAt(x_m, y_m).z(), -1.0, 1.0));
}

uint16_t Heightfield::MaterialAt(double x_m, double y_m) const {
  const long i = std::clamp(std::lround((x_m - min_m_.x()) / resolution_m_), 0L, static_cast<long>(nx_ - 1));
  const long j = std::clamp(std::lround((y_m - min_m_.y()) / resolution_m_), 0L, static_cast<long>(ny_ - 1));
  return materials_[static_cast<size_t>(j) * nx_ + static_cast<size_t>(i)];
}

}  // namespace lagr::sim
