// SteepGroundMarker: smooth faces too steep to climb, from the local ground
// slope fitted to the range points (beyond §3.1's obstacle test, which looks
// for patches rising "more than d and abruptly" and so misses a long uniform
// face: its column scan's ground reference climbs a smooth face pixel by
// pixel, every step small, and the face stays GROUND).
//
// After the column scan, the GROUND points of a frame are binned into
// world-aligned cells of cell_size_m (world frame W: z is up whatever the
// vehicle's attitude, so the slope is the one the vehicle would climb), and
// each cell with at least 3 of them gets its height: their median (robust to
// stereo's outliers and mismatched blobs). For each cell a plane is fitted by
// least squares to the heights of the cells of the square of side
// slope_patch_m centred on it, at their exact centres (fitting the points
// themselves would tilt the plane along the viewing rays, where stereo's
// range noise lies). The cell is steep when
//   - the patch's cells hold at least slope_fit_min_points points, in at
//     least 18 cells over at least 3 rows and 3 columns (sparse patches at
//     the edge of stereo range tilt by chance: measured up to 31° on the
//     level field of `quick` with 8 to 17 cells, at RMS 0.045 to 0.08 m),
//   - the plane is more than max_climb_slope_deg from level,
//   - and the heights lie close to it (RMS under slope_fit_max_rms_m): a
//     face, not the ragged heights of grass blades or clutter.
// With steep_edge_baseline_m above 0, a cell is also steep at the convex edge
// of a bank falling away: a cell of at least 10 GROUND points within 4 m of
// the vehicle, its median height at most d above the vehicle's, and the cell
// that baseline away along a row, column or diagonal (10 points too, within
// 4 m) lower by more than tan(max_climb_slope_deg) times their distance; both
// cells and those between them are steep. The patch's plane cannot see this: level ground and the
// bank's upper part bend it past slope_fit_max_rms_m. Nor can the column scan
// where an image column crosses the bank obliquely: along the column's trace
// a 40-degree bank falls at 0.84 sin(angle to its contour), under
// max_ground_slope below 37 degrees, so its ground reference follows the bank
// down as gentle ground (measured on `ford`, docs/learner.md). Only downward
// edges from ground at the vehicle's level count, so stereo's mismatches at the
// camera's height (the sky matched close by) make no edge with the ground.
// Every GROUND pixel whose point falls in a steep cell becomes OBSTACLE. Only
// GROUND points take part, and only GROUND labels change: what the column
// scan called an obstacle stays one, and level ground is untouched.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "perception/learner/appearance_histograms.h"
#include "perception/learner/perception_options.h"
#include "perception/stereo/range_image.h"

namespace lagr::perception {

class SteepGroundMarker {
 public:
  explicit SteepGroundMarker(const PerceptionOptions& options);

  // Turns the GROUND pixels of steep cells to OBSTACLE in `label` (row-major,
  // like `range`). Returns how many it changed.
  int Mark(const RangeImage& range, std::vector<PointLabel>* label);

  // The fit of the last Mark() around world point (x, y): for tests and
  // figures. False if that cell had no GROUND points.
  struct Fit {
    int points = 0;
    double slope_deg = 0.0;
    double rms_m = 0.0;
    bool steep = false;
  };
  bool FitAt(double x_m, double y_m, Fit* fit) const;

 private:
  Fit FitPatch(int cx, int cy) const;

  const double cell_m_;
  const int half_cells_;          // the patch spans 2 * half_cells_ + 1 cells per side
  const double max_gradient_;     // tan(max_climb_slope_deg)
  const double max_rms_m_;
  const int min_points_;
  const int edge_cells_;          // steep_edge_baseline_m in whole cells; 0: no edge test
  const float max_edge_above_m_;  // d: an edge's upper cell lies at most this above the vehicle
  // Scratch, reused across frames: the bounding grid of the frame's GROUND points.
  int64_t ix0_ = 0, iy0_ = 0;
  int nx_ = 0, ny_ = 0;
  Eigen::Vector2d origin_W_ = Eigen::Vector2d::Zero();
  std::vector<uint32_t> start_;   // per cell, its points' first index in z_ (counting sort); size cells + 1
  std::vector<float> z_;          // GROUND point heights, relative to the vehicle, grouped by cell
  std::vector<float> median_z_;   // per cell; NaN under 3 points
  std::vector<int8_t> steep_;  // -1 not yet fitted, 0 no, 1 yes
  std::vector<uint8_t> edge_;  // per cell, 1 at a steep edge
  std::vector<uint8_t> edge_usable_;  // per cell, 1 where it may take part in the edge test
  std::vector<uint32_t> scratch_fill_;
};

}  // namespace lagr::perception
