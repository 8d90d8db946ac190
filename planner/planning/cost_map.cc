#include "planner/planning/cost_map.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "planner/world_model/world_model.h"

namespace lagr::planner {
namespace {

// Whether cell (ix, iy) of `mask` has a neighbour in the grid outside the mask:
// one of its 4 sides, or of its 8 neighbours with `diagonals`.
bool OnMaskEdge(const GridGeometry& g, const std::vector<uint8_t>& mask, int ix, int iy, bool diagonals) {
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      if ((dx == 0 && dy == 0) || (!diagonals && dx != 0 && dy != 0)) continue;
      if (g.Contains(ix + dx, iy + dy) && !mask[g.Flat(ix + dx, iy + dy)]) return true;
    }
  }
  return false;
}

// Prices the never-observed cells within options.measured_depth_m of a
// measured obstacle (`measured`: or a felt one, with
// measured_depth_felt_only), counted in 8-connected steps through unknown
// cells only, at the measured price: the face stereo measured hides the
// ground behind it. A breadth-first search from every measured cell, one
// ring of steps at a time, so each cell is visited once.
void ExtendMeasuredFaces(const GridGeometry& g, const std::vector<uint8_t>& measured,
                         const std::vector<uint8_t>& unknown, const CostMapOptions& options, std::vector<float>& raw) {
  const int max_steps = static_cast<int>(std::floor(options.measured_depth_m / g.resolution_m + 1e-9));
  if (max_steps <= 0) return;
  const float price = static_cast<float>(options.probe_cost * options.measured_probe_factor);
  std::vector<uint8_t> reached = measured;
  std::vector<int64_t> frontier, next;
  for (int64_t f = 0; f < static_cast<int64_t>(measured.size()); ++f) {
    if (measured[f]) frontier.push_back(f);
  }
  for (int step = 1; step <= max_steps && !frontier.empty(); ++step) {
    next.clear();
    for (const int64_t f : frontier) {
      const int ix = static_cast<int>(f % g.width), iy = static_cast<int>(f / g.width);
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          if (!g.Contains(ix + dx, iy + dy)) continue;
          const int64_t n = g.Flat(ix + dx, iy + dy);
          if (reached[n] || !unknown[n]) continue;
          reached[n] = 1;
          raw[n] = std::max(raw[n], price);
          next.push_back(n);
        }
      }
    }
    frontier.swap(next);
  }
}

}  // namespace

CostMap CostMap::FromRawCosts(const GridGeometry& geometry, std::vector<float> raw_cost,
                              const CostMapOptions& options, std::vector<uint8_t> unknown,
                              const std::vector<uint8_t>& sensed) {
  options.Validate();
  if (static_cast<int64_t>(raw_cost.size()) != geometry.cell_count())
    throw std::invalid_argument("CostMap: raw cost size does not match the grid");
  if (!unknown.empty() && unknown.size() != raw_cost.size())
    throw std::invalid_argument("CostMap: unknown mask size does not match the grid");
  if (!sensed.empty() && sensed.size() != raw_cost.size())
    throw std::invalid_argument("CostMap: sensed-obstacle mask size does not match the grid");
  CostMap m;
  m.geometry_ = geometry;
  m.unknown_ = std::move(unknown);
  const int w = geometry.width, h = geometry.height;
  m.lethal_.assign(raw_cost.size(), 0);
  for (size_t i = 0; i < raw_cost.size(); ++i) {
    if (!std::isfinite(raw_cost[i])) {
      m.lethal_[i] = 1;
      raw_cost[i] = 0.0f;
    } else if (raw_cost[i] < 0.0f) {
      throw std::invalid_argument("CostMap: negative cell cost");
    }
  }
  // Stamp a disc around every lethal cell on a boundary (interior cells add
  // nothing): lethal within lethal_inflation_m, decaying cost out to cost_inflation_m.
  const double res = geometry.resolution_m;
  const double r_lethal = options.lethal_inflation_m, r_cost = std::max(options.cost_inflation_m, r_lethal);
  const int reach = static_cast<int>(std::floor(r_cost / res + 1e-9));
  struct Offset { int dx, dy; bool lethal; float cost; };
  std::vector<Offset> offsets;
  for (int dy = -reach; dy <= reach; ++dy) {
    for (int dx = -reach; dx <= reach; ++dx) {
      if (dx == 0 && dy == 0) continue;
      const double d = res * std::hypot(dx, dy);
      if (d <= r_lethal + 1e-9) {
        offsets.push_back({dx, dy, true, 0.0f});
      } else if (d <= r_cost + 1e-9 && r_cost > r_lethal) {
        const double f = 1.0 - (d - r_lethal) / (r_cost - r_lethal);
        offsets.push_back({dx, dy, false, static_cast<float>(options.inflation_cost * f)});
      }
    }
  }
  // Sensed-only obstacles grow the same way, into probe cost instead of lethal.
  const auto grow = [&](const std::vector<uint8_t>& mask, std::vector<uint8_t>& grown, std::vector<float>& extra) {
    for (int iy = 0; iy < h; ++iy) {
      for (int ix = 0; ix < w; ++ix) {
        if (!mask[geometry.Flat(ix, iy)] || !OnMaskEdge(geometry, mask, ix, iy, /*diagonals=*/false)) continue;
        for (const Offset& o : offsets) {
          const int nx = ix + o.dx, ny = iy + o.dy;
          if (!geometry.Contains(nx, ny)) continue;
          const int64_t f = geometry.Flat(nx, ny);
          if (o.lethal) grown[f] = 1;
          else extra[f] = std::max(extra[f], o.cost);
        }
      }
    }
  };
  std::vector<uint8_t> grown = m.lethal_;
  std::vector<float> extra(raw_cost.size(), 0.0f);
  grow(m.lethal_, grown, extra);
  m.obstacle_ = m.lethal_;
  if (!sensed.empty())
    for (size_t i = 0; i < sensed.size(); ++i) m.obstacle_[i] |= sensed[i];
  m.lethal_ = std::move(grown);
  std::vector<uint8_t> probed;
  std::vector<float> probe_extra;
  if (!sensed.empty()) {
    probed = sensed;
    probe_extra.assign(raw_cost.size(), 0.0f);
    grow(sensed, probed, probe_extra);
  }
  m.cost_.resize(raw_cost.size());
  const float probe = static_cast<float>(options.probe_cost);
  for (size_t i = 0; i < raw_cost.size(); ++i) {
    if (m.lethal_[i]) {
      m.cost_[i] = 0.0f;
    } else if (!probed.empty() && probed[i]) {
      m.cost_[i] = std::max(probe, raw_cost[i]) + extra[i];  // its own ramp is inside the probe cost
    } else {
      m.cost_[i] = raw_cost[i] + std::max(extra[i], probed.empty() ? 0.0f : probe_extra[i]);
    }
  }
  // The crossing cost sits in the grown obstacle's outermost ring: its cells
  // with a neighbour, diagonals included, outside it. Every way from outside
  // to the cells within runs at least one resolution through that ring (the
  // outside and the inner cells are two cells apart on one axis at least), so
  // (crossing / 2) / resolution per metre there charges each way in or out at
  // least half the crossing cost, and a cut corner no less.
  if (!probed.empty() && options.probe_crossing_cost_m > 0.0) {
    const float ring_cost = static_cast<float>(0.5 * options.probe_crossing_cost_m / res);
    for (int iy = 0; iy < h; ++iy) {
      for (int ix = 0; ix < w; ++ix) {
        const int64_t f = geometry.Flat(ix, iy);
        if (probed[f] && !m.lethal_[f] && OnMaskEdge(geometry, probed, ix, iy, /*diagonals=*/true))
          m.cost_[f] += ring_cost;
      }
    }
  }
  return m;
}

CostMap CostMap::FromWorldModel(const WorldModel& wm, const CostMapOptions& options) {
  const GridGeometry& g = wm.geometry();
  std::vector<float> raw(g.cell_count());
  std::vector<uint8_t> unknown(g.cell_count(), 0);
  std::vector<uint8_t> sensed;
  if (options.probe_cost > 0.0) sensed.assign(g.cell_count(), 0);
  const bool extend_measured = options.measured_depth_m > 0.0 && options.probe_cost > 0.0;
  std::vector<uint8_t> measured;
  if (extend_measured) measured.assign(g.cell_count(), 0);
  for (int iy = 0; iy < g.height; ++iy) {
    for (int ix = 0; ix < g.width; ++ix) {
      const int64_t f = g.Flat(ix, iy);
      const auto p = wm.ObstacleProbability(ix, iy);
      if (!p) {
        raw[f] = static_cast<float>(options.unknown_cost);
        unknown[f] = 1;
        continue;
      }
      // A measured obstacle kept apart from probing: lethal, or priced at
      // measured_probe_factor times the probe cost.
      const bool measured_apart = !options.probe_measured && wm.ObstacleIsMeasured(ix, iy);
      if (extend_measured && *p >= options.lethal_probability &&
          (options.measured_depth_felt_only ? wm.ObstacleIsFelt(ix, iy) : measured_apart))
        measured[f] = 1;
      if (*p >= options.lethal_probability && !sensed.empty() && !wm.ObstacleIsFelt(ix, iy) &&
          (!measured_apart || options.measured_probe_factor > 0.0) &&
          (options.probe_relief || !wm.ObstacleIsRelief(ix, iy))) {
        raw[f] = static_cast<float>(options.probe_cost * (measured_apart ? options.measured_probe_factor : 1.0));
        sensed[f] = 1;
      } else if (*p >= options.lethal_probability) {
        raw[f] = std::numeric_limits<float>::infinity();
      } else {
        raw[f] = static_cast<float>(options.cost_per_probability * std::max(0.0, *p - options.free_probability));
      }
    }
  }
  if (extend_measured) ExtendMeasuredFaces(g, measured, unknown, options, raw);
  return FromRawCosts(g, std::move(raw), options, std::move(unknown), sensed);
}

bool CostMap::IsLethalAt(const Eigen::Vector2d& p) const {
  const auto c = geometry_.CellOf(p);
  return !c || IsLethal(c->ix, c->iy);
}

double CostMap::CostAt(const Eigen::Vector2d& p) const {
  const auto c = geometry_.CellOf(p);
  if (!c || IsLethal(c->ix, c->iy)) return std::numeric_limits<double>::infinity();
  return Cost(c->ix, c->iy);
}

double CostMap::ObstacleDistanceWithin(const Eigen::Vector2d& p, double max_m) const {
  const double res = geometry_.resolution_m;
  const auto c = geometry_.CellOf(p);
  if (!c) return 0.0;
  const int reach = static_cast<int>(std::ceil(max_m / res)) + 1;
  double best = max_m;
  for (int dy = -reach; dy <= reach; ++dy) {
    for (int dx = -reach; dx <= reach; ++dx) {
      const int ix = c->ix + dx, iy = c->iy + dy;
      const double d = (geometry_.CenterOf(ix, iy) - p).norm();
      if (d >= best) continue;
      if (!geometry_.Contains(ix, iy) || obstacle_[geometry_.Flat(ix, iy)]) best = d;
    }
  }
  return best;
}

int64_t CostMap::lethal_count() const { return std::count(lethal_.begin(), lethal_.end(), 1); }

std::optional<double> CostMap::SegmentCost(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
  // Amanatides-Woo traversal in cell units; each cell contributes the length of
  // the segment inside it times (1 + cost). Touching a cell for zero length (a
  // diagonal through a corner) does not count as entering it.
  const double res = geometry_.resolution_m;
  const double ax = (a.x() - geometry_.origin_W_m.x()) / res, ay = (a.y() - geometry_.origin_W_m.y()) / res;
  const double bx = (b.x() - geometry_.origin_W_m.x()) / res, by = (b.y() - geometry_.origin_W_m.y()) / res;
  const double w = geometry_.width, h = geometry_.height;
  if (!(ax >= 0 && ay >= 0 && ax <= w && ay <= h && bx >= 0 && by >= 0 && bx <= w && by <= h))
    return std::nullopt;
  const double length_m = (b - a).norm();
  int ix = std::min(static_cast<int>(ax), geometry_.width - 1);
  int iy = std::min(static_cast<int>(ay), geometry_.height - 1);
  const int ex = std::min(static_cast<int>(bx), geometry_.width - 1);
  const int ey = std::min(static_cast<int>(by), geometry_.height - 1);
  const double dx = bx - ax, dy = by - ay;
  const int sx = dx > 0 ? 1 : -1, sy = dy > 0 ? 1 : -1;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double tdx = dx != 0 ? std::abs(1.0 / dx) : kInf;
  const double tdy = dy != 0 ? std::abs(1.0 / dy) : kInf;
  double tmx = dx != 0 ? ((dx > 0 ? (ix + 1 - ax) : (ax - ix)) * tdx) : kInf;
  double tmy = dy != 0 ? ((dy > 0 ? (iy + 1 - ay) : (ay - iy)) * tdy) : kInf;
  double t = 0.0, total = 0.0;
  constexpr double kMinPiece = 1e-9;
  for (int guard = 0; guard < 4 * (geometry_.width + geometry_.height) + 8; ++guard) {
    const bool last = (ix == ex && iy == ey);
    const double t_next = last ? 1.0 : std::min({tmx, tmy, 1.0});
    const double piece = (t_next - t) * length_m;
    if (piece > kMinPiece) {
      if (!geometry_.Contains(ix, iy)) return std::nullopt;
      const int64_t f = geometry_.Flat(ix, iy);
      if (lethal_[f]) return std::nullopt;
      total += piece * (1.0 + cost_[f]);
    }
    t = t_next;
    if (last || t >= 1.0) break;
    if (tmx < tmy) {
      ix += sx;
      tmx += tdx;
    } else {
      iy += sy;
      tmy += tdy;
    }
  }
  return total;
}

}  // namespace lagr::planner
