#include "planner/planner_options.h"

#include <algorithm>

#include <fmt/format.h>

#include "tools/common/config_error.h"

namespace lagr::planner {
namespace {

void RequirePositive(const char* name, double v) {
  if (!(v > 0.0)) throw ConfigError(fmt::format("planner.{} ({}) must be positive", name, v));
}
void RequireNonNegative(const char* name, double v) {
  if (!(v >= 0.0)) throw ConfigError(fmt::format("planner.{} ({}) must not be negative", name, v));
}
void RequireIn(const char* name, double v, double lo, double hi) {
  if (!(v >= lo && v <= hi))
    throw ConfigError(fmt::format("planner.{} ({}) must be in [{}, {}]", name, v, lo, hi));
}

}  // namespace

void WorldModelOptions::Validate() const {
  RequirePositive("world_model.resolution_m", resolution_m);
  RequireNonNegative("world_model.margin_m", margin_m);
  RequirePositive("world_model.stereo_weight", stereo_weight);
  RequirePositive("world_model.learned_near_weight", learned_near_weight);
  RequirePositive("world_model.learned_far_weight", learned_far_weight);
  RequirePositive("world_model.estimate_weight_scale", estimate_weight_scale);
  RequirePositive("world_model.infrared_weight", infrared_weight);
  RequirePositive("world_model.driven_weight", driven_weight);
  RequirePositive("world_model.bumper_weight", bumper_weight);
  RequirePositive("world_model.stall_weight", stall_weight);
  RequirePositive("world_model.max_weight", max_weight);
  const double strongest = std::max({stereo_weight, learned_near_weight, learned_far_weight,
                                     infrared_weight, driven_weight, bumper_weight, stall_weight});
  if (max_weight < strongest)
    throw ConfigError(fmt::format(
        "planner.world_model.max_weight ({}) must be at least the largest source weight ({})",
        max_weight, strongest));
  RequireIn("world_model.hit_floor_probability", hit_floor_probability, 0.0, 1.0);
  RequireIn("world_model.hit_clear_probability", hit_clear_probability, 0.0, 1.0);
  RequirePositive("world_model.full_confidence_weight", full_confidence_weight);
  RequirePositive("world_model.stereo_max_range_m", stereo_max_range_m);
}

void CostMapOptions::Validate() const {
  RequireNonNegative("cost_map.unknown_cost", unknown_cost);
  RequireNonNegative("cost_map.cost_per_probability", cost_per_probability);
  RequireIn("cost_map.free_probability", free_probability, 0.0, lethal_probability);
  RequireIn("cost_map.lethal_probability", lethal_probability, 0.0, 1.0);
  if (lethal_probability <= 0.0)
    throw ConfigError(fmt::format("planner.cost_map.lethal_probability ({}) must be positive",
                                  lethal_probability));
  RequirePositive("cost_map.vehicle_length_m", vehicle_length_m);
  RequirePositive("cost_map.vehicle_width_m", vehicle_width_m);
  RequireNonNegative("cost_map.lethal_inflation_m", lethal_inflation_m);
  RequireNonNegative("cost_map.cost_inflation_m", cost_inflation_m);
  RequireNonNegative("cost_map.inflation_cost", inflation_cost);
  RequireNonNegative("cost_map.probe_cost", probe_cost);
}

void OmplPlannerOptions::Validate() const {
  if (planner != "rrtstar" && planner != "informed_rrtstar" && planner != "bitstar" &&
      planner != "abitstar" && planner != "grid")
    throw ConfigError(fmt::format(
        "planner.ompl.planner ({}) must be one of rrtstar, informed_rrtstar, bitstar, abitstar, grid",
        planner));
  if (budget_iterations <= 0)
    throw ConfigError(fmt::format("planner.ompl.budget_iterations ({}) must be positive", budget_iterations));
  if (heuristic != "coarse_grid" && heuristic != "euclidean")
    throw ConfigError(
        fmt::format("planner.ompl.heuristic ({}) must be coarse_grid or euclidean", heuristic));
  RequirePositive("ompl.coarse_resolution_m", coarse_resolution_m);
  if (samples_per_batch <= 0)
    throw ConfigError(fmt::format("planner.ompl.samples_per_batch ({}) must be positive", samples_per_batch));
  RequireIn("ompl.corridor_fraction", corridor_fraction, 0.0, 1.0);
  RequireNonNegative("ompl.corridor_slack", corridor_slack);
  RequirePositive("ompl.rewire_factor", rewire_factor);
  if (refine_rounds < 0)
    throw ConfigError(fmt::format("planner.ompl.refine_rounds ({}) must not be negative", refine_rounds));
  RequirePositive("ompl.refine_max_segment_m", refine_max_segment_m);
  if (seed < 0) throw ConfigError(fmt::format("planner.ompl.seed ({}) must not be negative", seed));
}

void ReplannerOptions::Validate() const {
  RequirePositive("replanner.cycle_period_s", cycle_period_s);
  RequirePositive("replanner.replan_period_s", replan_period_s);
  RequireNonNegative("replanner.cost_increase_fraction", cost_increase_fraction);
  RequirePositive("replanner.retry_period_s", retry_period_s);
}

void PathFollowerOptions::Validate() const {
  RequirePositive("follower.lookahead_m", lookahead_m);
  RequireIn("follower.max_speed_mps", max_speed_mps, 1e-3, 1.3);
  RequirePositive("follower.track_width_m", track_width_m);
  RequireIn("follower.turn_in_place_rad", turn_in_place_rad, 0.0, 3.15);
  RequirePositive("follower.turn_in_place_rate_radps", turn_in_place_rate_radps);
  RequirePositive("follower.max_yaw_rate_radps", max_yaw_rate_radps);
  RequireNonNegative("follower.goal_slow_distance_m", goal_slow_distance_m);
  RequireNonNegative("follower.min_speed_mps", min_speed_mps);
  if (min_speed_mps > max_speed_mps)
    throw ConfigError(fmt::format("planner.follower.min_speed_mps ({}) must not exceed max_speed_mps ({})",
                                  min_speed_mps, max_speed_mps));
  RequirePositive("follower.slow_cost", slow_cost);
  RequireNonNegative("follower.slow_window_m", slow_window_m);
}

void ReflexOptions::Validate() const {
  RequirePositive("reflexes.backup_distance_m", backup_distance_m);
  RequireIn("reflexes.backup_speed_mps", backup_speed_mps, 1e-3, 1.3);
  RequirePositive("reflexes.backup_timeout_s", backup_timeout_s);
  RequireNonNegative("reflexes.hit_ahead_m", hit_ahead_m);
  RequireNonNegative("reflexes.hit_half_width_m", hit_half_width_m);
  RequireNonNegative("reflexes.ir_slow_m", ir_slow_m);
  RequireNonNegative("reflexes.ir_stop_m", ir_stop_m);
  if (ir_stop_m > ir_slow_m)
    throw ConfigError(fmt::format("planner.reflexes.ir_stop_m ({}) must not exceed ir_slow_m ({})",
                                  ir_stop_m, ir_slow_m));
  RequirePositive("reflexes.stuck_time_s", stuck_time_s);
  RequirePositive("reflexes.stuck_progress_m", stuck_progress_m);
  RequirePositive("reflexes.stall_current_a", stall_current_a);
  RequirePositive("reflexes.stall_speed_mps", stall_speed_mps);
  RequirePositive("reflexes.stall_time_s", stall_time_s);
}

void NavigatorOptions::Validate() const {
  RequirePositive("navigator.goal_tolerance_m", goal_tolerance_m);
  RequirePositive("navigator.time_limit_s", time_limit_s);
  RequirePositive("navigator.driven_mark_every_m", driven_mark_every_m);
}

void PlannerOptions::Validate() const {
  world_model.Validate();
  cost_map.Validate();
  ompl.Validate();
  replanner.Validate();
  follower.Validate();
  reflexes.Validate();
  navigator.Validate();
}

PlannerOptions PlannerOptions::FromYaml(YamlMap& m) {
  PlannerOptions o;
  const Range pos = Range::Positive();
  const Range nonneg = Range::NonNegative();
  if (auto w = m.GetMap("world_model")) {
    auto& x = o.world_model;
    x.resolution_m = w->Get("resolution_m", x.resolution_m, pos);
    x.margin_m = w->Get("margin_m", x.margin_m, nonneg);
    x.stereo_weight = w->Get("stereo_weight", x.stereo_weight, pos);
    x.learned_near_weight = w->Get("learned_near_weight", x.learned_near_weight, pos);
    x.learned_far_weight = w->Get("learned_far_weight", x.learned_far_weight, pos);
    x.estimate_weight_scale = w->Get("estimate_weight_scale", x.estimate_weight_scale, pos);
    x.learned_far_max_probability =
        w->Get("learned_far_max_probability", x.learned_far_max_probability, Range::Closed(0.0, 1.0));
    x.infrared_weight = w->Get("infrared_weight", x.infrared_weight, pos);
    x.driven_weight = w->Get("driven_weight", x.driven_weight, pos);
    x.bumper_weight = w->Get("bumper_weight", x.bumper_weight, pos);
    x.stall_weight = w->Get("stall_weight", x.stall_weight, pos);
    x.max_weight = w->Get("max_weight", x.max_weight, pos);
    x.hit_floor_probability = w->Get("hit_floor_probability", x.hit_floor_probability, Range::Closed(0.0, 1.0));
    x.hit_clear_probability = w->Get("hit_clear_probability", x.hit_clear_probability, Range::Closed(0.0, 1.0));
    x.full_confidence_weight = w->Get("full_confidence_weight", x.full_confidence_weight, pos);
    x.stereo_max_range_m = w->Get("stereo_max_range_m", x.stereo_max_range_m, pos);
    x.ir_forward_m = w->Get("ir_forward_m", x.ir_forward_m);
    x.ir_lateral_m = w->Get("ir_lateral_m", x.ir_lateral_m, nonneg);
    w->Finish();
  }
  if (auto c = m.GetMap("cost_map")) {
    auto& x = o.cost_map;
    x.unknown_cost = c->Get("unknown_cost", x.unknown_cost, nonneg);
    x.cost_per_probability = c->Get("cost_per_probability", x.cost_per_probability, nonneg);
    x.free_probability = c->Get("free_probability", x.free_probability, Range::Closed(0.0, 1.0));
    x.lethal_probability = c->Get("lethal_probability", x.lethal_probability, Range::LeftOpen(0.0, 1.0));
    x.vehicle_length_m = c->Get("vehicle_length_m", x.vehicle_length_m, pos);
    x.vehicle_width_m = c->Get("vehicle_width_m", x.vehicle_width_m, pos);
    x.lethal_inflation_m = c->Get("lethal_inflation_m", x.lethal_inflation_m, nonneg);
    x.cost_inflation_m = c->Get("cost_inflation_m", x.cost_inflation_m, nonneg);
    x.inflation_cost = c->Get("inflation_cost", x.inflation_cost, nonneg);
    x.probe_cost = c->Get("probe_cost", x.probe_cost, nonneg);
    c->Finish();
  }
  if (auto p = m.GetMap("ompl")) {
    auto& x = o.ompl;
    x.planner = p->GetEnum("planner", x.planner, {"rrtstar", "informed_rrtstar", "bitstar", "abitstar", "grid"});
    x.budget_iterations = p->GetInt("budget_iterations", x.budget_iterations, Range::Closed(1, 1e9));
    x.heuristic = p->GetEnum("heuristic", x.heuristic, {"coarse_grid", "euclidean"});
    x.coarse_resolution_m = p->Get("coarse_resolution_m", x.coarse_resolution_m, pos);
    x.samples_per_batch = p->GetInt("samples_per_batch", x.samples_per_batch, Range::Closed(1, 1e7));
    x.corridor_fraction = p->Get("corridor_fraction", x.corridor_fraction, Range::Closed(0.0, 1.0));
    x.corridor_slack = p->Get("corridor_slack", x.corridor_slack, nonneg);
    x.rewire_factor = p->Get("rewire_factor", x.rewire_factor, pos);
    x.refine = p->GetBool("refine", x.refine);
    x.refine_rounds = p->GetInt("refine_rounds", x.refine_rounds, Range::Closed(0, 1000));
    x.refine_max_segment_m = p->Get("refine_max_segment_m", x.refine_max_segment_m, pos);
    x.seed = p->GetInt("seed", x.seed, Range::Closed(0, 2e9));
    p->Finish();
  }
  if (auto r = m.GetMap("replanner")) {
    auto& x = o.replanner;
    x.cycle_period_s = r->Get("cycle_period_s", x.cycle_period_s, pos);
    x.replan_period_s = r->Get("replan_period_s", x.replan_period_s, pos);
    x.cost_increase_fraction = r->Get("cost_increase_fraction", x.cost_increase_fraction, nonneg);
    x.retry_period_s = r->Get("retry_period_s", x.retry_period_s, pos);
    r->Finish();
  }
  if (auto f = m.GetMap("follower")) {
    auto& x = o.follower;
    x.lookahead_m = f->Get("lookahead_m", x.lookahead_m, pos);
    x.max_speed_mps = f->Get("max_speed_mps", x.max_speed_mps, Range::LeftOpen(0.0, 1.3));
    x.track_width_m = f->Get("track_width_m", x.track_width_m, pos);
    x.turn_in_place_rad = f->Get("turn_in_place_rad", x.turn_in_place_rad, Range::Closed(0.0, 3.15));
    x.turn_in_place_rate_radps = f->Get("turn_in_place_rate_radps", x.turn_in_place_rate_radps, pos);
    x.max_yaw_rate_radps = f->Get("max_yaw_rate_radps", x.max_yaw_rate_radps, pos);
    x.goal_slow_distance_m = f->Get("goal_slow_distance_m", x.goal_slow_distance_m, nonneg);
    x.min_speed_mps = f->Get("min_speed_mps", x.min_speed_mps, nonneg);
    x.slow_cost = f->Get("slow_cost", x.slow_cost, pos);
    x.slow_window_m = f->Get("slow_window_m", x.slow_window_m, nonneg);
    f->Finish();
  }
  if (auto r = m.GetMap("reflexes")) {
    auto& x = o.reflexes;
    x.backup_distance_m = r->Get("backup_distance_m", x.backup_distance_m, pos);
    x.backup_speed_mps = r->Get("backup_speed_mps", x.backup_speed_mps, Range::LeftOpen(0.0, 1.3));
    x.backup_timeout_s = r->Get("backup_timeout_s", x.backup_timeout_s, pos);
    x.hit_ahead_m = r->Get("hit_ahead_m", x.hit_ahead_m, nonneg);
    x.hit_half_width_m = r->Get("hit_half_width_m", x.hit_half_width_m, nonneg);
    x.ir_slow_m = r->Get("ir_slow_m", x.ir_slow_m, nonneg);
    x.ir_stop_m = r->Get("ir_stop_m", x.ir_stop_m, nonneg);
    x.stuck_time_s = r->Get("stuck_time_s", x.stuck_time_s, pos);
    x.stuck_progress_m = r->Get("stuck_progress_m", x.stuck_progress_m, pos);
    x.stall_current_a = r->Get("stall_current_a", x.stall_current_a, pos);
    x.stall_speed_mps = r->Get("stall_speed_mps", x.stall_speed_mps, pos);
    x.stall_time_s = r->Get("stall_time_s", x.stall_time_s, pos);
    r->Finish();
  }
  if (auto n = m.GetMap("navigator")) {
    auto& x = o.navigator;
    x.goal_tolerance_m = n->Get("goal_tolerance_m", x.goal_tolerance_m, pos);
    x.time_limit_s = n->Get("time_limit_s", x.time_limit_s, pos);
    x.driven_mark_every_m = n->Get("driven_mark_every_m", x.driven_mark_every_m, pos);
    n->Finish();
  }
  m.Finish();
  try {
    o.Validate();
  } catch (const ConfigError& e) {
    // Cross-field checks have no single key: locate them at the section.
    throw ConfigError(fmt::format("{}: {}", m.Location(""), e.what()));
  }
  return o;
}

PlannerOptions PlannerOptions::LoadFile(const std::string& path) {
  YamlMap root = YamlMap::LoadFile(path);
  PlannerOptions o;
  if (auto p = root.GetMap("planner")) o = FromYaml(*p);
  return o;
}

}  // namespace lagr::planner
