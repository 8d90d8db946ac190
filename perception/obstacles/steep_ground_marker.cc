#include "perception/obstacles/steep_ground_marker.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <bit>

namespace lagr::perception {
namespace {
constexpr int kMinCells = 18;  // cells with a height a patch needs (of 25 with the default patch)
// The edge test's cells: enough points for a steady median, and near enough
// that stereo's height noise (growing with the square of range) stays well
// under the edge's fall (0.19 m over 0.4 m at 25 deg).
constexpr uint32_t kEdgeMinPoints = 10;
constexpr double kEdgeReachM = 4.0;
}  // namespace

SteepGroundMarker::SteepGroundMarker(const PerceptionOptions& options)
    : cell_m_(options.cell_size_m),
      half_cells_(std::max(0, static_cast<int>(std::lround(0.5 * options.slope_patch_m / options.cell_size_m - 0.5)))),
      max_gradient_(options.max_climb_slope_deg >= 90.0 ? std::numeric_limits<double>::infinity()
                                                        : std::tan(options.max_climb_slope_deg * M_PI / 180.0)),
      max_rms_m_(options.slope_fit_max_rms_m),
      min_points_(options.slope_fit_min_points),
      edge_cells_(static_cast<int>(std::lround(options.steep_edge_baseline_m / options.cell_size_m))),
      max_edge_above_m_(static_cast<float>(options.max_step_m)) {}

int SteepGroundMarker::Mark(const RangeImage& range, std::vector<PointLabel>* label) {
  const std::size_t n = range.state.size();
  auto ground = [&](std::size_t i) { return (*label)[i] == PointLabel::kGround && range.state[i] == RangeState::kNear; };
  // The bounding grid of the GROUND points.
  int64_t lo_x = std::numeric_limits<int64_t>::max(), lo_y = lo_x, hi_x = std::numeric_limits<int64_t>::min(),
          hi_y = hi_x;
  for (std::size_t i = 0; i < n; ++i) {
    if (!ground(i)) continue;
    const Eigen::Vector3f& p = range.points_W[i];
    const int64_t cx = static_cast<int64_t>(std::floor(p.x() / cell_m_));
    const int64_t cy = static_cast<int64_t>(std::floor(p.y() / cell_m_));
    lo_x = std::min(lo_x, cx), hi_x = std::max(hi_x, cx), lo_y = std::min(lo_y, cy), hi_y = std::max(hi_y, cy);
  }
  nx_ = ny_ = 0;
  if (lo_x > hi_x) return 0;
  ix0_ = lo_x, iy0_ = lo_y;
  nx_ = static_cast<int>(hi_x - lo_x + 1);
  ny_ = static_cast<int>(hi_y - lo_y + 1);
  origin_W_ = Eigen::Vector2d(static_cast<double>(ix0_) * cell_m_, static_cast<double>(iy0_) * cell_m_);
  const std::size_t cells = static_cast<std::size_t>(nx_) * ny_;
  const float z0_m = static_cast<float>(range.X_WV.translation().z());  // heights relative to the vehicle
  steep_.assign(cells, -1);
  auto cell_of = [&](const Eigen::Vector3f& p) {
    const int cx = static_cast<int>(static_cast<int64_t>(std::floor(p.x() / cell_m_)) - ix0_);
    const int cy = static_cast<int>(static_cast<int64_t>(std::floor(p.y() / cell_m_)) - iy0_);
    return static_cast<std::size_t>(cy) * nx_ + cx;
  };
  // Counting sort of the heights by cell, then each cell's median.
  start_.assign(cells + 1, 0);
  for (std::size_t i = 0; i < n; ++i)
    if (ground(i)) ++start_[cell_of(range.points_W[i]) + 1];
  for (std::size_t c = 0; c < cells; ++c) start_[c + 1] += start_[c];
  z_.resize(start_[cells]);
  {
    std::vector<uint32_t>& fill = scratch_fill_;
    fill.assign(start_.begin(), start_.end() - 1);
    for (std::size_t i = 0; i < n; ++i)
      if (ground(i)) z_[fill[cell_of(range.points_W[i])]++] = range.points_W[i].z() - z0_m;
  }
  median_z_.assign(cells, std::numeric_limits<float>::quiet_NaN());
  for (std::size_t c = 0; c < cells; ++c) {
    const uint32_t k = start_[c + 1] - start_[c];
    if (k < 3) continue;
    float* b = z_.data() + start_[c];
    std::nth_element(b, b + k / 2, b + k);
    median_z_[c] = b[k / 2];
  }
  edge_.assign(cells, 0);
  if (edge_cells_ > 0 && std::isfinite(max_gradient_)) {
    // Which cells may take part, found once: each is tested as the upper
    // cell and as the lower one of up to eight pairs.
    const Eigen::Vector2d vehicle_W = range.X_WV.translation().head<2>();
    edge_usable_.assign(cells, 0);
    for (int y = 0; y < ny_; ++y)
      for (int x = 0; x < nx_; ++x) {
        const std::size_t c = static_cast<std::size_t>(y) * nx_ + x;
        if (start_[c + 1] - start_[c] < kEdgeMinPoints || std::isnan(median_z_[c])) continue;
        const Eigen::Vector2d centre = origin_W_ + cell_m_ * Eigen::Vector2d(x + 0.5, y + 0.5);
        edge_usable_[c] = (centre - vehicle_W).norm() <= kEdgeReachM ? 1 : 0;
      }
    const int k = edge_cells_;
    const int steps[8][2] = {{k, 0}, {-k, 0}, {0, k}, {0, -k}, {k, k}, {k, -k}, {-k, k}, {-k, -k}};
    for (int y = 0; y < ny_; ++y)
      for (int x = 0; x < nx_; ++x) {
        const std::size_t c = static_cast<std::size_t>(y) * nx_ + x;
        if (!edge_usable_[c] || median_z_[c] > max_edge_above_m_) continue;
        for (const auto& s : steps) {
          const int ox = x + s[0], oy = y + s[1];
          if (ox < 0 || oy < 0 || ox >= nx_ || oy >= ny_) continue;
          const std::size_t o = static_cast<std::size_t>(oy) * nx_ + ox;
          if (!edge_usable_[o]) continue;
          const double run_m = cell_m_ * std::hypot(s[0], s[1]);
          if (median_z_[c] - median_z_[o] <= max_gradient_ * run_m) continue;
          // The fall lies between them: they and the cells between are the edge.
          for (int j = 0; j <= k; ++j)
            edge_[static_cast<std::size_t>(y + j * s[1] / k) * nx_ + (x + j * s[0] / k)] = 1;
        }
      }
  }
  int changed = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!ground(i)) continue;
    const std::size_t c = cell_of(range.points_W[i]);
    if (edge_[c]) {
      (*label)[i] = PointLabel::kObstacle, ++changed;
      continue;
    }
    if (steep_[c] < 0) steep_[c] = FitPatch(static_cast<int>(c % nx_), static_cast<int>(c / nx_)).steep ? 1 : 0;
    if (steep_[c] == 1) (*label)[i] = PointLabel::kObstacle, ++changed;
  }
  return changed;
}

SteepGroundMarker::Fit SteepGroundMarker::FitPatch(int cx, int cy) const {
  // z = a + b dx + c dy over the patch's cells with a height, dx and dy their
  // centres' offsets in cells: the normal equations of the centred sums.
  double n = 0, sx = 0, sy = 0, sz = 0, sxx = 0, sxy = 0, syy = 0, sxz = 0, syz = 0, szz = 0;
  int points = 0;
  uint32_t rows = 0, cols = 0;  // bit masks of the occupied rows and columns
  for (int y = std::max(0, cy - half_cells_); y <= std::min(ny_ - 1, cy + half_cells_); ++y)
    for (int x = std::max(0, cx - half_cells_); x <= std::min(nx_ - 1, cx + half_cells_); ++x) {
      const std::size_t c = static_cast<std::size_t>(y) * nx_ + x;
      const float z = median_z_[c];
      if (std::isnan(z)) continue;
      const double dx = x - cx, dy = y - cy;
      n += 1, sx += dx, sy += dy, sz += z, sxx += dx * dx, sxy += dx * dy, syy += dy * dy;
      sxz += dx * z, syz += dy * z, szz += static_cast<double>(z) * z;
      points += static_cast<int>(start_[c + 1] - start_[c]);
      rows |= 1u << std::min(31, y - cy + half_cells_), cols |= 1u << std::min(31, x - cx + half_cells_);
    }
  Fit fit;
  fit.points = points;
  if (n < kMinCells || std::popcount(rows) < 3 || std::popcount(cols) < 3) return fit;
  const double mx = sx / n, my = sy / n, mz = sz / n;
  const double cxx = sxx / n - mx * mx, cxy = sxy / n - mx * my, cyy = syy / n - my * my;
  const double cxz = sxz / n - mx * mz, cyz = syz / n - my * mz, czz = szz / n - mz * mz;
  const double det = cxx * cyy - cxy * cxy;
  if (det <= 1e-9) return fit;
  const double gx = (cyy * cxz - cxy * cyz) / det, gy = (cxx * cyz - cxy * cxz) / det;  // per cell
  const double gradient = std::hypot(gx, gy) / cell_m_;
  fit.slope_deg = std::atan(gradient) * 180.0 / M_PI;
  fit.rms_m = std::sqrt(std::max(0.0, czz - gx * cxz - gy * cyz));
  fit.steep = points >= min_points_ && gradient > max_gradient_ && fit.rms_m < max_rms_m_;
  return fit;
}

bool SteepGroundMarker::FitAt(double x_m, double y_m, Fit* fit) const {
  const int64_t cx = static_cast<int64_t>(std::floor(x_m / cell_m_)) - ix0_;
  const int64_t cy = static_cast<int64_t>(std::floor(y_m / cell_m_)) - iy0_;
  if (cx < 0 || cy < 0 || cx >= nx_ || cy >= ny_) return false;
  const std::size_t c = static_cast<std::size_t>(cy) * nx_ + cx;
  if (start_[c + 1] == start_[c]) return false;
  *fit = FitPatch(static_cast<int>(cx), static_cast<int>(cy));
  return true;
}

}  // namespace lagr::perception
