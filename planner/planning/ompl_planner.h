// OmplPlanner: plans a path for the footprint centre over a CostMap with OMPL 1.5.
//
// State space: R^2 (east, north) bounded by the grid. Heading is not planned:
// the skid-steer LAGR vehicle turns in place, and the follower handles heading.
// Objective: J = integral of (1 + cost) ds, each motion's cost is the exact
// walk over the cells it crosses (CostMap::SegmentCost), so a long edge cannot
// skip an expensive cell ("motion-cost interpolation" at the exact cell
// boundaries). Validity: a state is valid outside lethal cells; a motion is
// valid when no cell it crosses is lethal. That walk is exact, i.e. finer than
// any sampling step, replacing OMPL's default 0.1 m discrete check which clipped
// 0.2 m cell corners. The footprint is accounted for by the cost map's lethal
// inflation (planner/planning/cost_map.h).
// Cost-to-go heuristic: the straight-line distance, or a coarse grid
// cost-to-go (planner/planning/coarse_cost_to_go.h) which BIT* uses to order its search
// and the informed sampler uses to reject samples that cannot improve the
// current solution.
// Planner: rrtstar, informed_rrtstar, bitstar or abitstar (or `grid`: the exact
// grid path, for comparison), followed by RefinePath (planner/planning/path_refiner.h).
// Budget: a number of planner-loop iterations (calls of the termination
// condition), never wall time.
// Determinism: samples come from our own std::mt19937_64 seeded from
// (seed, plan_index) for every plan, so a plan depends only on the map, the
// query, the seed and the index. OMPL's global RNG seed (which only acts before
// the first planner exists) is set once per process from the same seed by
// SeedOmplOnce; RRT*'s own goal bias, its only use of that RNG, is set to 0
// and our sampler returns the goal for 5 % of RRT*'s samples instead.
// Default (measured best, docs/planner.md): BIT* with the coarse-grid
// heuristic, 70 % corridor samples, 5000 iterations, then RefinePath.
#pragma once

#include <cstdint>
#include <string>

#include <Eigen/Core>

#include "planner/planning/cost_map.h"
#include "planner/planning/path.h"
#include "planner/planner_options.h"

namespace lagr::planner {

struct PlanResult {
  bool solved = false;
  Path path;
  double cost = 0.0;         // exact J of `path` when solved
  double raw_cost = 0.0;     // J before refinement
  int iterations = 0;        // termination checks used
  // Rejection-sampling tries of the informed sampler: at most 1000 a sample,
  // and a slice found empty is not sampled again, so the work of a plan stays
  // within a bound set by its iteration budget whatever the map.
  int64_t sample_tries = 0;
  std::string message;       // why it failed
};

// Sets OMPL's process-wide seed the first time it is called (later calls do
// nothing, as OMPL ignores them). Call it at process start with the world seed.
void SeedOmplOnce(uint64_t seed);

class OmplPlanner {
 public:
  explicit OmplPlanner(const OmplPlannerOptions& options);

  PlanResult Plan(const CostMap& map, const Eigen::Vector2d& start_W_m, const Eigen::Vector2d& goal_W_m,
                  uint64_t plan_index = 0) const;

  const OmplPlannerOptions& options() const { return options_; }

 private:
  const OmplPlannerOptions options_;
};

}  // namespace lagr::planner
