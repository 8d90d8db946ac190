// Replanner: decides when to plan, on the simulation clock.
//   - Every cycle_period_s it re-validates the current path's remainder (from
//     the vehicle's projection onto it) on the latest cost map: if it now
//     enters a lethal cell, or its cost rose by more than
//     cost_increase_fraction since the last cycle, it replans at once.
//   - Every replan_period_s it plans afresh and keeps the new path only if it
//     is cheaper than the remainder of the current one.
//   - A caller can force a plan (after a bumper reflex).
//   - When OMPL fails, the last path is kept if it is still valid, the
//     failure is counted and reported, and a retry follows after
//     retry_period_s. An invalid path is dropped: the vehicle stops rather
//     than drives blind.
// Each plan uses the next plan index, so a run's plans are a deterministic
// sequence for a given seed.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "planner/planning/cost_map.h"
#include "planner/planning/ompl_planner.h"
#include "planner/planning/path.h"
#include "planner/planner_options.h"

namespace lagr::planner {

struct ReplanStatus {
  bool cycle_ran = false;    // this call was a cycle (validation happened)
  bool planned = false;      // a plan was attempted
  bool path_changed = false; // a new path was adopted
  bool plan_failed = false;
  bool has_path = false;
  std::string reason;        // why it planned ("no path", "path blocked", ...) or why it failed
  // When planned: the current path's remainder cost before the plan and the
  // new plan's cost, from the vehicle (NaN where there is none).
  double remainder_cost = std::numeric_limits<double>::quiet_NaN();
  double plan_cost = std::numeric_limits<double>::quiet_NaN();
};

class Replanner {
 public:
  Replanner(const ReplannerOptions& options, const OmplPlannerOptions& planner_options);

  // Call every control step; work happens only when a cycle is due or `force`.
  ReplanStatus Update(double t_s, const CostMap& map, const Eigen::Vector2d& position_W_m,
                      const Eigen::Vector2d& goal_W_m, bool force);

  bool has_path() const { return !path_.empty(); }
  const Path& path() const { return path_; }
  int plan_count() const { return plan_count_; }
  int failure_count() const { return failure_count_; }
  const ReplannerOptions& options() const { return options_; }

  // The part of `path` still ahead of `position` (starting at the first free
  // point near it) and its exact cost (nullopt if it enters a lethal cell).
  static std::optional<double> RemainderCost(const CostMap& map, const Path& path,
                                             const Eigen::Vector2d& position_W_m);

 private:
  PlanResult PlanFrom(const CostMap& map, const Eigen::Vector2d& position_W_m, const Eigen::Vector2d& goal_W_m);

  const ReplannerOptions options_;
  OmplPlanner planner_;
  Path path_;
  double next_cycle_t_s_ = -1e300;
  double last_plan_t_s_ = -1e300;
  double next_retry_t_s_ = -1e300;
  std::optional<double> last_remainder_cost_;
  uint64_t plan_index_ = 0;
  int plan_count_ = 0;
  int failure_count_ = 0;
};

}  // namespace lagr::planner
