#include "planner/planning/replanner.h"

#include <cmath>
#include <deque>
#include <vector>

namespace lagr::planner {
namespace {

// The nearest free cell centre within 2 m, for a vehicle whose centre sits in
// an inflated cell (after a bumper hit, or grazing a wall), or for a goal.
std::optional<Eigen::Vector2d> NearestFree(const CostMap& map, const Eigen::Vector2d& p) {
  const GridGeometry& g = map.geometry();
  const auto c = g.CellOf(p);
  if (!c) return std::nullopt;
  if (!map.IsLethal(c->ix, c->iy)) return p;
  const int reach = static_cast<int>(std::ceil(2.0 / g.resolution_m));
  std::optional<Eigen::Vector2d> best;
  double best_d = 1e300;
  for (int dy = -reach; dy <= reach; ++dy)
    for (int dx = -reach; dx <= reach; ++dx) {
      const int x = c->ix + dx, y = c->iy + dy;
      if (!g.Contains(x, y) || map.IsLethal(x, y)) continue;
      const double d = (g.CenterOf(x, y) - p).norm();
      if (d < best_d - 1e-12) {
        best_d = d;
        best = g.CenterOf(x, y);
      }
    }
  return best;
}

}  // namespace

Replanner::Replanner(const ReplannerOptions& options, const OmplPlannerOptions& planner_options)
    : options_(options), planner_(planner_options) {
  options_.Validate();
}

std::optional<double> Replanner::RemainderCost(const CostMap& map, const Path& path, const Eigen::Vector2d& p) {
  if (path.empty()) return std::nullopt;
  Path rest = path.Suffix(path.ClosestArcLength(p));
  // Skip a lethal lead-in (the vehicle may stand in an inflated cell).
  const double total = rest.Length();
  double s = 0.0;
  while (map.IsLethalAt(rest.PointAt(s))) {
    s += 0.05;
    if (s > total) return std::nullopt;
  }
  if (s > 0.0) rest = rest.Suffix(s);
  return ExactPathCost(map, rest);
}

PlanResult Replanner::PlanFrom(const CostMap& map, const Eigen::Vector2d& position, const Eigen::Vector2d& goal) {
  ++plan_count_;
  const auto from = NearestFree(map, position);
  if (!from) {
    PlanResult r;
    r.message = "no free cell within 2 m of the vehicle";
    return r;
  }
  // A goal under a (possibly false) obstacle is approached at the nearest free
  // cell: closer up, stereo tells whether the goal itself is clear.
  const auto to = NearestFree(map, goal);
  if (!to) {
    PlanResult r;
    r.message = "no free cell within 2 m of the goal";
    return r;
  }
  PlanResult r = planner_.Plan(map, *from, *to, plan_index_++);
  if (r.solved && (*from - position).norm() > 1e-9)
    r.path.points_W_m.insert(r.path.points_W_m.begin(), position);  // the escape leg
  return r;
}

ReplanStatus Replanner::Update(double t_s, const CostMap& map, const Eigen::Vector2d& position,
                               const Eigen::Vector2d& goal, bool force) {
  ReplanStatus st;
  st.has_path = has_path();
  if (t_s < next_cycle_t_s_ && !force) return st;
  st.cycle_ran = true;
  next_cycle_t_s_ = t_s + options_.cycle_period_s;

  std::string need;
  std::optional<double> remainder;
  if (has_path()) {
    remainder = RemainderCost(map, path_, position);
    if (!remainder) {
      need = "path blocked";
    } else if (last_remainder_cost_ && *remainder > *last_remainder_cost_ * (1.0 + options_.cost_increase_fraction)) {
      need = "path cost rose";
    } else if (t_s - last_plan_t_s_ >= options_.replan_period_s) {
      need = "periodic";
    }
  } else {
    need = "no path";
  }
  if (force) need = "forced";
  last_remainder_cost_ = remainder;
  // Retry a failed plan only after retry_period_s, unless the path is gone or blocked.
  if (need.empty() || (t_s < next_retry_t_s_ && !force && remainder)) {
    st.has_path = has_path();
    return st;
  }
  st.planned = true;
  st.reason = need;
  last_plan_t_s_ = t_s;
  if (remainder) st.remainder_cost = *remainder;
  PlanResult r = PlanFrom(map, position, goal);
  if (r.solved) {
    const auto new_cost = RemainderCost(map, r.path, position);
    if (new_cost) st.plan_cost = *new_cost;
    if (!remainder || need != "periodic" || (new_cost && *new_cost < *remainder)) {
      path_ = std::move(r.path);
      st.path_changed = true;
      last_remainder_cost_ = RemainderCost(map, path_, position);
    }
  } else {
    ++failure_count_;
    st.plan_failed = true;
    st.reason = need + ": " + r.message;
    next_retry_t_s_ = t_s + options_.retry_period_s;
    if (!remainder) path_ = Path{};  // never drive a path that enters a lethal cell
  }
  st.has_path = has_path();
  return st;
}

}  // namespace lagr::planner
