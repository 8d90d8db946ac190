#include "planner/planning/path_refiner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

namespace lagr::planner {
namespace {

using Points = std::vector<Eigen::Vector2d>;

double SegCost(const CostMap& map, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const auto c = map.SegmentCost(a, b);
  return c ? *c : std::numeric_limits<double>::infinity();
}

Points Shortcut(const CostMap& map, const Points& in, int window) {
  if (in.size() < 3) return in;
  std::vector<double> prefix(in.size(), 0.0);  // cost along the path up to vertex i
  for (size_t i = 1; i < in.size(); ++i) prefix[i] = prefix[i - 1] + SegCost(map, in[i - 1], in[i]);
  Points out{in.front()};
  size_t i = 0;
  while (i + 1 < in.size()) {
    size_t next = i + 1;
    const size_t last = std::min(in.size() - 1, i + static_cast<size_t>(window));
    for (size_t j = last; j >= i + 2; --j) {
      const double direct = SegCost(map, in[i], in[j]);
      if (direct < prefix[j] - prefix[i] - 1e-12) {
        next = j;
        break;
      }
    }
    out.push_back(in[next]);
    i = next;
  }
  return out;
}

Points Subdivide(const Points& in, double max_segment_m) {
  Points out{in.front()};
  for (size_t i = 1; i < in.size(); ++i) {
    const double l = (in[i] - in[i - 1]).norm();
    const int n = std::max(1, static_cast<int>(std::ceil(l / max_segment_m - 1e-9)));
    for (int k = 1; k <= n; ++k) out.push_back(in[i - 1] + (static_cast<double>(k) / n) * (in[i] - in[i - 1]));
  }
  return out;
}

void Relax(const CostMap& map, Points& p, double step_m) {
  static const double kDirs[8][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1},
                                     {0.70710678, 0.70710678}, {0.70710678, -0.70710678},
                                     {-0.70710678, 0.70710678}, {-0.70710678, -0.70710678}};
  for (size_t i = 1; i + 1 < p.size(); ++i) {
    double best = SegCost(map, p[i - 1], p[i]) + SegCost(map, p[i], p[i + 1]);
    for (int improved = 0; improved < 4; ++improved) {  // a few moves per vertex per step
      std::optional<Eigen::Vector2d> best_q;
      for (const auto& d : kDirs) {
        const Eigen::Vector2d q = p[i] + step_m * Eigen::Vector2d(d[0], d[1]);
        const double c = SegCost(map, p[i - 1], q) + SegCost(map, q, p[i + 1]);
        if (c < best - 1e-12) {
          best = c;
          best_q = q;
        }
      }
      if (!best_q) break;
      p[i] = *best_q;
    }
  }
}

}  // namespace

Path RefinePath(const CostMap& map, const Path& path, const RefineOptions& options) {
  if (path.points_W_m.size() < 2 || !ExactPathCost(map, path)) return path;
  Points p = Shortcut(map, path.points_W_m, options.shortcut_window);
  if (options.rounds > 0) {
    p = Subdivide(p, options.max_segment_m);
    double step = 0.5 * options.max_segment_m;
    for (int r = 0; r < options.rounds; ++r, step *= 0.5) Relax(map, p, step);
    p = Shortcut(map, p, options.shortcut_window);
  }
  Path out{std::move(p)};
  // Each accepted step lowered the cost; keep the input if rounding says otherwise.
  const auto before = ExactPathCost(map, path), after = ExactPathCost(map, out);
  if (!after || *after > *before) return path;
  return out;
}

}  // namespace lagr::planner
