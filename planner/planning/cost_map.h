// CostMap: what the planners plan over. Each cell has a non-negative cost per
// metre added to the path length, or is lethal (never entered). The cost of a
// path is   J = integral over the path of (1 + cost(x)) ds,
// i.e. length plus the integral of cell cost, evaluated exactly by walking the
// cells a straight segment crosses (SegmentCost), so no step size can skip an
// expensive or lethal cell.
//
// From the world model: obstacle probability p >= lethal_probability is lethal
// (with probe_cost > 0, as learn mode runs, only where the obstacle is felt:
// a hit or felt model evidence; sensed-only obstacles then cost probe_cost per
// metre -- measured_probe_factor times that where the cell's own stereo points
// say obstacle, with probe_measured false as shipped, and with
// measured_depth_m the unknown cells that far behind such a cell (or, with
// measured_depth_felt_only, behind a felt obstacle) too --
// plus probe_crossing_cost_m once per crossing, so the planner drives
// into them when going round costs more, and what the vehicle then feels,
// driving on or bumping, decides; §3.1 step 4);
// otherwise cost = cost_per_probability * max(0, p - free_probability);
// never-observed cells cost unknown_cost (optimistic). With cost 6 p, ground
// read at p = 0.05 through label noise costs three times as much as unknown
// ground (0.1); a free band (e.g. 0.15) removes that, but is off by default
// because lane measured worse with it (docs/planner.md). Footprint: the planners treat the footprint centre
// as a point, and lethal cells are inflated by lethal_inflation_m (default half
// the vehicle width, 0.35 m, measured between cell centres) rather than by the
// half length (0.6 m), which would close every opening narrower than 1.2 m +
// a cell: an opening of w metres keeps about w/res - 2 free cells for the
// centre, so the vehicle fits wherever it is wider than the vehicle plus a
// cell. Beyond that a cost decaying linearly from inflation_cost to 0 at
// cost_inflation_m (the circumscribed radius) keeps paths off walls, because the
// 1.2 m long body swings wider than its width while turning.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "planner/world_model/grid_geometry.h"
#include "planner/planner_options.h"

namespace lagr::planner {

class WorldModel;

class CostMap {
 public:
  // `raw_cost` per cell (row-major, iy * width + ix): cost per metre, or +inf
  // for lethal. Applies the inflation of `options`. `unknown` may be empty.
  // `sensed` (may be empty) marks sensed-only obstacles: they and their
  // lethal_inflation_m ring cost at least options.probe_cost, and the decaying
  // inflation cost surrounds them as it does lethal cells; the grown region's
  // outermost ring also carries options.probe_crossing_cost_m.
  static CostMap FromRawCosts(const GridGeometry& geometry, std::vector<float> raw_cost,
                              const CostMapOptions& options, std::vector<uint8_t> unknown = {},
                              const std::vector<uint8_t>& sensed = {});
  static CostMap FromWorldModel(const WorldModel& world_model, const CostMapOptions& options);

  const GridGeometry& geometry() const { return geometry_; }
  // Cell queries: cheap, no bounds check beyond debug asserts.
  bool IsLethal(int ix, int iy) const { return lethal_[geometry_.Flat(ix, iy)] != 0; }
  bool IsUnknown(int ix, int iy) const { return !unknown_.empty() && unknown_[geometry_.Flat(ix, iy)] != 0; }
  float Cost(int ix, int iy) const { return cost_[geometry_.Flat(ix, iy)]; }
  // Outside the grid counts as lethal.
  bool IsLethalAt(const Eigen::Vector2d& p_W_m) const;
  // Cost per metre at a point (lethal and outside: +inf).
  double CostAt(const Eigen::Vector2d& p_W_m) const;
  // Distance from p to the centre of the nearest obstacle cell (lethal or
  // sensed-only, before inflation), if one lies within max_m; else max_m.
  // Outside the grid counts as obstacle. Cost grows with (max_m / res)^2.
  double ObstacleDistanceWithin(const Eigen::Vector2d& p_W_m, double max_m) const;

  // Exact integral of (1 + cost) along the segment a-b; nullopt if the segment
  // passes through a lethal cell or leaves the grid.
  std::optional<double> SegmentCost(const Eigen::Vector2d& a_W_m, const Eigen::Vector2d& b_W_m) const;
  bool SegmentIsFree(const Eigen::Vector2d& a_W_m, const Eigen::Vector2d& b_W_m) const {
    return SegmentCost(a_W_m, b_W_m).has_value();
  }
  int64_t lethal_count() const;

 private:
  CostMap() = default;

  GridGeometry geometry_;
  std::vector<float> cost_;
  std::vector<uint8_t> lethal_;
  std::vector<uint8_t> obstacle_;  // lethal or sensed-only, before inflation
  std::vector<uint8_t> unknown_;
};

}  // namespace lagr::planner
