// `lagr bench planner --out FILE.json`: plan quality and speed of the OMPL
// planners against the exact 8-connected grid optimum (planner/planning/grid_planner.h).
//
// A fixed set of seeded cost maps (40 m and 100 m across, 0.2 m cells) with
// graded costs (a sum of Gaussian bumps) and lethal blobs (discs and wall
// segments), start and goal in opposite corners; and wooded maps (many small
// trunks, MakeWoodsMap). Every planner
// configuration plans every map once (plans are deterministic); every path and
// the grid optimum are scored with the same exact measure, J = integral of
// (1 + cost) ds, and every path is sampled at 5 mm steps to count samples in
// lethal cells (violations). Reported per planner and budget: median and worst
// ratio J / J_grid, median wall time per plan, failures, violations; under
// `default`, the default planner's figures on the 100 m maps.
#include <array>
#include <chrono>
#include <cmath>
#include <random>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "planner/planning/cost_map.h"
#include "planner/planning/grid_planner.h"
#include "planner/planning/ompl_planner.h"
#include "planner/planning/path.h"
#include "planner/planner_options.h"
#include "tools/bench/bench_registry.h"

namespace lagr::tools {
namespace {

using planner::CostMap;
using planner::GridGeometry;

struct BenchMap {
  std::string name;
  std::string group;  // "40m", "100m" or "woods": the figures are reported per group
  double size_m = 0.0;
  CostMap map;
  Eigen::Vector2d start, goal;
  double grid_cost = 0.0;
  double grid_ms = 0.0;
};

CostMap MakeCostMap(double size_m, uint64_t seed, const Eigen::Vector2d& start, const Eigen::Vector2d& goal) {
  GridGeometry g;
  g.resolution_m = 0.2;
  g.width = g.height = static_cast<int>(std::lround(size_m / g.resolution_m));
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  // A point in the unit square, y drawn first (one draw a statement: argument
  // order is the compiler's choice, and the maps must not depend on it).
  auto unit_point = [&] {
    const double y = u(rng);
    return Eigen::Vector2d(u(rng), y);
  };
  std::vector<float> raw(g.cell_count(), 0.0f);
  // Graded costs: Gaussian bumps, clipped to [0, 5] per metre.
  const int bumps = static_cast<int>(size_m / 2.5);
  struct Bump { Eigen::Vector2d c; double a, s; };
  std::vector<Bump> bs;
  for (int i = 0; i < bumps; ++i)
    bs.push_back({unit_point() * size_m, 0.5 + 3.5 * u(rng), 1.5 + (size_m / 12.0) * u(rng)});
  for (int iy = 0; iy < g.height; ++iy)
    for (int ix = 0; ix < g.width; ++ix) {
      const Eigen::Vector2d p = g.CenterOf(ix, iy);
      double c = 0.0;
      for (const auto& b : bs) {
        const double d2 = (p - b.c).squaredNorm() / (b.s * b.s);
        if (d2 < 9.0) c += b.a * std::exp(-0.5 * d2);
      }
      raw[g.Flat(ix, iy)] = static_cast<float>(std::min(c, 5.0));
    }
  // Lethal blobs: discs and wall segments.
  const int discs = static_cast<int>(size_m * size_m / 90.0);
  for (int i = 0; i < discs; ++i) {
    const Eigen::Vector2d c = unit_point() * size_m;
    const double r = 0.4 + 2.2 * u(rng);
    for (int iy = 0; iy < g.height; ++iy)
      for (int ix = 0; ix < g.width; ++ix)
        if ((g.CenterOf(ix, iy) - c).norm() <= r) raw[g.Flat(ix, iy)] = std::numeric_limits<float>::infinity();
  }
  const int walls = static_cast<int>(size_m / 8.0);
  for (int i = 0; i < walls; ++i) {
    const Eigen::Vector2d a = unit_point() * size_m;
    const double ang = 2.0 * M_PI * u(rng), len = 3.0 + 0.12 * size_m * u(rng);
    const Eigen::Vector2d d(std::cos(ang), std::sin(ang));
    for (double s = 0.0; s <= len; s += 0.05) {
      if (auto c = g.CellOf(a + s * d)) raw[g.Flat(c->ix, c->iy)] = std::numeric_limits<float>::infinity();
    }
  }
  // Keep start and goal clear.
  for (const Eigen::Vector2d& q : {start, goal})
    for (int iy = 0; iy < g.height; ++iy)
      for (int ix = 0; ix < g.width; ++ix)
        if ((g.CenterOf(ix, iy) - q).norm() <= 2.5) raw[g.Flat(ix, iy)] = 0.0f;
  return CostMap::FromRawCosts(g, std::move(raw), planner::CostMapOptions{});
}

// A wood as the oracle's world model sees one: 70 trunks (0.3 to 0.8 m across)
// at least 3 m apart across a 54 m x 36 m map, each a lethal disc grown by
// half the vehicle's width (0.35 m) inside a cost ring decaying from 3 to 0 over
// the next 0.7 m (cost_map.h's inflation). Many small obstacles: the map kind
// on which an informed sampler's rejection loop once cost seconds a plan.
CostMap MakeWoodsMap(uint64_t seed, double start_x_m, Eigen::Vector2d* start, Eigen::Vector2d* goal) {
  GridGeometry g;
  g.resolution_m = 0.2;
  g.width = 270;
  g.height = 180;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  *start = Eigen::Vector2d(start_x_m, 18.0);
  *goal = Eigen::Vector2d(52.0, 18.0);
  std::vector<std::pair<Eigen::Vector2d, double>> trunks;
  for (int tries = 0; trunks.size() < 70 && tries < 100000; ++tries) {
    const Eigen::Vector2d c(6.0 + 42.0 * u(rng), 3.0 + 30.0 * u(rng));
    const double r = 0.15 + 0.25 * u(rng);
    bool clear = (c - *start).norm() > 1.5 && (c - *goal).norm() > 3.0;
    for (const auto& t : trunks) clear = clear && (c - t.first).norm() >= 3.0;
    if (clear) trunks.emplace_back(c, r);
  }
  std::vector<float> raw(g.cell_count(), 0.0f);
  for (int iy = 0; iy < g.height; ++iy)
    for (int ix = 0; ix < g.width; ++ix) {
      const Eigen::Vector2d p = g.CenterOf(ix, iy);
      float& c = raw[g.Flat(ix, iy)];
      for (const auto& [centre, r] : trunks) {
        const double d = (p - centre).norm() - r - 0.35;
        if (d <= 0.0) c = std::numeric_limits<float>::infinity();
        else if (d < 0.7) c = std::max(c, static_cast<float>(3.0 * (1.0 - d / 0.7)));
      }
    }
  return CostMap::FromRawCosts(g, std::move(raw), planner::CostMapOptions{});
}

double MsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

std::vector<BenchMap> MakeMaps(bool quick) {
  std::vector<BenchMap> maps;
  const int per_size = quick ? 1 : 5;
  for (double size : {40.0, 100.0}) {
    if (quick && size > 40.0) break;
    for (int i = 0; i < per_size; ++i) {
      for (uint64_t attempt = 0;; ++attempt) {
        const uint64_t seed = 1000 * static_cast<uint64_t>(size) + 17 * i + 100000 * attempt;
        const Eigen::Vector2d start(2.0, 2.0 + 0.3 * i), goal(size - 2.0, size - 2.5 - 0.2 * i);
        BenchMap m{fmt::format("{}m_{}", static_cast<int>(size), i), fmt::format("{}m", static_cast<int>(size)), size,
                   MakeCostMap(size, seed, start, goal), start, goal};
        const auto t0 = std::chrono::steady_clock::now();
        const auto plan = planner::PlanOnGrid(m.map, start, goal);
        m.grid_ms = MsSince(t0);
        if (!plan) continue;  // blocked: next attempt
        m.grid_cost = plan->cost;
        maps.push_back(std::move(m));
        break;
      }
    }
  }
  while (quick && maps.size() > 2) maps.pop_back();
  if (quick && maps.size() < 2) {
    // A second small map: the first 40 m map's seed shifted.
    const Eigen::Vector2d start(2.0, 2.0), goal(38.0, 37.0);
    BenchMap m{"40m_q", "40m", 40.0, MakeCostMap(40.0, 777, start, goal), start, goal};
    if (auto plan = planner::PlanOnGrid(m.map, start, goal)) {
      m.grid_cost = plan->cost;
      maps.push_back(std::move(m));
    }
  }
  // Plans from the wood's edge, from partway in and from close to the goal
  // (the replans of a drive through it).
  for (int i = 0; i < (quick ? 3 : 12); ++i) {
    Eigen::Vector2d start, goal;
    CostMap map = MakeWoodsMap(500 + i / 3, std::array<double, 3>{2.0, 30.0, 48.5}[i % 3], &start, &goal);
    BenchMap m{fmt::format("woods_{}", i), "woods", 54.0, std::move(map), start, goal};
    const auto t0 = std::chrono::steady_clock::now();
    const auto plan = planner::PlanOnGrid(m.map, start, goal);
    m.grid_ms = MsSince(t0);
    if (!plan) continue;
    m.grid_cost = plan->cost;
    maps.push_back(std::move(m));
  }
  return maps;
}

struct Config {
  std::string label;
  planner::OmplPlannerOptions options;
};

nlohmann::json Summarize(const std::vector<double>& ratios, const std::vector<double>& walls, int failures,
                         int64_t violations, int plans) {
  nlohmann::json j;
  j["plans"] = plans;
  j["failures"] = failures;
  j["lethal_violations"] = violations;
  if (!ratios.empty()) {
    j["median_ratio"] = Median(ratios);
    j["worst_ratio"] = *std::max_element(ratios.begin(), ratios.end());
  } else {
    j["median_ratio"] = nullptr;
    j["worst_ratio"] = nullptr;
  }
  j["median_wall_ms"] = walls.empty() ? 0.0 : Median(walls);
  j["max_wall_ms"] = walls.empty() ? 0.0 : *std::max_element(walls.begin(), walls.end());
  return j;
}

nlohmann::json RunPlannerBench(const BenchOptions& bench) {
  const auto maps = MakeMaps(bench.quick);
  const planner::OmplPlannerOptions defaults;
  planner::SeedOmplOnce(static_cast<uint64_t>(defaults.seed));
  std::vector<Config> configs;
  auto add = [&](const std::string& planner_name, int budget, const std::string& heuristic, bool refine,
                 double corridor = -1.0, double coarse_resolution_m = -1.0) {
    Config c;
    c.options = defaults;
    if (corridor >= 0.0) c.options.corridor_fraction = corridor;
    if (coarse_resolution_m > 0.0) c.options.coarse_resolution_m = coarse_resolution_m;
    c.options.planner = planner_name;
    c.options.budget_iterations = budget;
    c.options.heuristic = heuristic;
    c.options.refine = refine;
    c.label = fmt::format("{}/{}{}{}/{}/{}", planner_name, heuristic,
                          heuristic == "coarse_grid" && c.options.coarse_resolution_m != defaults.coarse_resolution_m
                              ? fmt::format("@{}m", c.options.coarse_resolution_m)
                              : "",
                          heuristic == "coarse_grid" ? fmt::format("+corridor{}", c.options.corridor_fraction) : "",
                          refine ? "refine" : "raw", budget);
    configs.push_back(c);
  };
  add(defaults.planner, defaults.budget_iterations, defaults.heuristic, defaults.refine);  // the default first
  if (!bench.quick) {
    for (int b : {1000, 3000, 10000}) add("bitstar", b, "euclidean", false);  // plain BIT*
    for (int b : {3000, 10000}) add("bitstar", b, "euclidean", true);
    for (int b : {1000, 3000, 10000}) add("bitstar", b, "coarse_grid", false);
    for (int b : {1000, 3000, 10000, 20000}) add("bitstar", b, "coarse_grid", true);
    for (int b : {3000, 10000}) add("bitstar", b, "coarse_grid", true, 0.0);  // heuristic, no corridor
    // The cost-to-go on finer cells, down to the map's own (0.2 m: nothing pooled).
    for (double r : {0.4, 0.2}) add("bitstar", defaults.budget_iterations, "coarse_grid", true, -1.0, r);
    for (int b : {3000, 10000}) add("abitstar", b, "coarse_grid", true);
    for (int b : {3000, 10000}) add("rrtstar", b, "euclidean", true);
    for (int b : {3000, 10000}) add("informed_rrtstar", b, "coarse_grid", true);
    add("grid", 1, "euclidean", true);  // the grid path itself, refined (not OMPL)
  }
  nlohmann::json out;
  out["maps"] = nlohmann::json::array();
  std::vector<double> grid_ms_100;
  for (const auto& m : maps) {
    out["maps"].push_back({{"name", m.name}, {"group", m.group}, {"size_m", m.size_m}, {"grid_cost", m.grid_cost},
                           {"grid_wall_ms", m.grid_ms}, {"lethal_cells", m.map.lethal_count()}});
    if (m.group == "100m") grid_ms_100.push_back(m.grid_ms);
  }
  if (!grid_ms_100.empty()) out["grid_reference_median_wall_ms_100m"] = Median(grid_ms_100);
  out["planners"] = nlohmann::json::array();
  for (size_t ci = 0; ci < configs.size(); ++ci) {
    const Config& c = configs[ci];
    const planner::OmplPlanner p(c.options);
    nlohmann::json entry{{"label", c.label}, {"planner", c.options.planner},
                         {"budget_iterations", c.options.budget_iterations},
                         {"heuristic", c.options.heuristic}, {"refine", c.options.refine}};
    for (const std::string group : {"40m", "100m", "woods"}) {
      std::vector<double> ratios, walls;
      int failures = 0, plans = 0;
      int64_t violations = 0;
      for (const auto& m : maps) {
        if (m.group != group) continue;
        ++plans;
        const auto t0 = std::chrono::steady_clock::now();
        const auto r = p.Plan(m.map, m.start, m.goal, 0);
        walls.push_back(MsSince(t0));
        if (!r.solved) {
          ++failures;
          fmt::print(stderr, "  {} failed on {}: {}\n", c.label, m.name, r.message);
          continue;
        }
        const auto sampled = planner::SamplePathCost(m.map, r.path, 0.005);
        violations += sampled.lethal_samples;
        ratios.push_back(r.cost / m.grid_cost);
      }
      if (plans == 0) continue;
      entry[group] = Summarize(ratios, walls, failures, violations, plans);
    }
    fmt::print(stderr, "{}: {}\n", c.label, entry.dump());
    if (ci == 0) {
      out["default"] = entry.contains("100m") ? entry["100m"] : entry["40m"];
      out["default"]["planner"] = c.label;
      if (entry.contains("woods")) out["default_woods"] = entry["woods"];
    }
    out["planners"].push_back(entry);
  }
  return out;
}

const bool kRegistered = RegisterBench(
    {"planner", "OMPL planners vs the exact grid optimum on seeded 40 m, 100 m and wooded cost maps", &RunPlannerBench});

}  // namespace
}  // namespace lagr::tools
