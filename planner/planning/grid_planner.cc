#include "planner/planning/grid_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

namespace lagr::planner {
namespace {

constexpr double kSqrt2 = 1.41421356237309504880;
constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};

struct QueueEntry {
  double f;
  int64_t cell;
  bool operator>(const QueueEntry& o) const { return f > o.f || (f == o.f && cell > o.cell); }
};
using MinQueue = std::priority_queue<QueueEntry, std::vector<QueueEntry>, std::greater<QueueEntry>>;

}  // namespace

std::optional<GridPlan> PlanOnGrid(const CostMap& map, const Eigen::Vector2d& start, const Eigen::Vector2d& goal) {
  const GridGeometry& g = map.geometry();
  const auto sc = g.CellOf(start), gc = g.CellOf(goal);
  if (!sc || !gc || map.IsLethal(sc->ix, sc->iy) || map.IsLethal(gc->ix, gc->iy)) return std::nullopt;
  const int64_t n = g.cell_count();
  const double res = g.resolution_m;
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<int64_t> parent(n, -1);
  std::vector<uint8_t> closed(n, 0);
  const int64_t s = g.Flat(sc->ix, sc->iy), t = g.Flat(gc->ix, gc->iy);
  auto octile = [&](int ix, int iy) {
    const double dx = std::abs(ix - gc->ix), dy = std::abs(iy - gc->iy);
    return res * (std::max(dx, dy) + (kSqrt2 - 1.0) * std::min(dx, dy));
  };
  MinQueue open;
  dist[s] = 0.0;
  open.push({octile(sc->ix, sc->iy), s});
  int64_t expanded = 0;
  while (!open.empty()) {
    const int64_t c = open.top().cell;
    open.pop();
    if (closed[c]) continue;
    closed[c] = 1;
    ++expanded;
    if (c == t) break;
    const int cx = static_cast<int>(c % g.width), cy = static_cast<int>(c / g.width);
    const double wc = 1.0 + map.Cost(cx, cy);
    for (int k = 0; k < 8; ++k) {
      const int nx = cx + kDx[k], ny = cy + kDy[k];
      if (!g.Contains(nx, ny) || map.IsLethal(nx, ny)) continue;
      if (k >= 4 && (map.IsLethal(cx + kDx[k], cy) || map.IsLethal(cx, cy + kDy[k]))) continue;
      const int64_t nf = g.Flat(nx, ny);
      if (closed[nf]) continue;
      const double step = (k >= 4 ? kSqrt2 : 1.0) * res * 0.5 * (wc + 1.0 + map.Cost(nx, ny));
      if (dist[c] + step < dist[nf]) {
        dist[nf] = dist[c] + step;
        parent[nf] = c;
        open.push({dist[nf] + octile(nx, ny), nf});
      }
    }
  }
  if (!closed[t]) return std::nullopt;
  GridPlan plan;
  plan.expanded = expanded;
  std::vector<Eigen::Vector2d> centres;
  for (int64_t c = t; c != -1; c = parent[c])
    centres.push_back(g.CenterOf(static_cast<int>(c % g.width), static_cast<int>(c / g.width)));
  std::reverse(centres.begin(), centres.end());
  plan.path.points_W_m.push_back(start);
  for (const auto& p : centres)
    if ((p - plan.path.points_W_m.back()).norm() > 1e-9) plan.path.points_W_m.push_back(p);
  if ((goal - plan.path.points_W_m.back()).norm() > 1e-9) plan.path.points_W_m.push_back(goal);
  if (plan.path.points_W_m.size() == 1) plan.path.points_W_m.push_back(goal);
  const auto cost = ExactPathCost(map, plan.path);
  if (!cost) return std::nullopt;  // start/goal offsets crossed a lethal corner: cannot happen inside free cells
  plan.cost = *cost;
  return plan;
}

std::vector<double> ComputeCostToGo(int width, int height, double res, const std::vector<float>& weight,
                                    CellIndex goal_cell) {
  const int64_t n = static_cast<int64_t>(width) * height;
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  auto blocked = [&](int x, int y) { return weight[static_cast<int64_t>(y) * width + x] <= 0.0f; };
  if (goal_cell.ix < 0 || goal_cell.iy < 0 || goal_cell.ix >= width || goal_cell.iy >= height) return dist;
  MinQueue open;
  const int64_t t = static_cast<int64_t>(goal_cell.iy) * width + goal_cell.ix;
  dist[t] = 0.0;
  open.push({0.0, t});
  while (!open.empty()) {
    const auto [d, c] = open.top();
    open.pop();
    if (d > dist[c]) continue;
    const int cx = static_cast<int>(c % width), cy = static_cast<int>(c / width);
    const double wc = weight[c] > 0.0f ? weight[c] : 1.0;  // the goal cell may be blocked
    for (int k = 0; k < 8; ++k) {
      const int nx = cx + kDx[k], ny = cy + kDy[k];
      if (nx < 0 || ny < 0 || nx >= width || ny >= height || blocked(nx, ny)) continue;
      if (k >= 4 && (blocked(cx + kDx[k], cy) && blocked(cx, cy + kDy[k]))) continue;
      const int64_t nf = static_cast<int64_t>(ny) * width + nx;
      const double nd = d + (k >= 4 ? kSqrt2 : 1.0) * res * 0.5 * (wc + weight[nf]);
      if (nd < dist[nf]) {
        dist[nf] = nd;
        open.push({nd, nf});
      }
    }
  }
  return dist;
}

}  // namespace lagr::planner
