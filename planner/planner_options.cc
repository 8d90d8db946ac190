#include "planner/planner_options.h"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

namespace lagr::planner {

const Settings<WorldModelOptions>& WorldModelOptions::Declaration() {
  using O = WorldModelOptions;
  static const Settings<O> s = [] {
    const Range pos = Range::Positive(), unit = Range::Closed(0.0, 1.0);
    Settings<O> s("planner.world_model", "how evidence is fused into the world model");
    s.Field("resolution_m", &O::resolution_m, pos, "m", "cell size");
    s.Field("margin_m", &O::margin_m, Range::NonNegative(), "m",
            "added around the start/goal box (`WorldModel::ForCourse`)");
    s.Field("stereo_weight", &O::stereo_weight, pos, "", "weight of a stereo label");
    s.Field("learned_near_weight", &O::learned_near_weight, pos, "", "learner, within stereo range");
    s.Field("learned_far_weight", &O::learned_far_weight, pos, "", "classification beyond stereo");
    s.Field("estimate_weight_scale", &O::estimate_weight_scale, pos, "",
            "the learner's current stereo estimate of a cell weighs `stereo_weight` × this (estimate layer above)");
    s.Field("learned_far_max_probability", &O::learned_far_max_probability, unit, "",
            "far evidence alone never exceeds this (keep it under `lethal_probability`: far classification raises "
            "cost, never blocks)");
    s.Field("infrared_weight", &O::infrared_weight, pos, "", "IR ray cells");
    s.Field("infrared_clears_relief", &O::infrared_clears_relief,
            "a clear IR ray clears relief cells too (a steep face's foot, a drop's bank and bed: ground below the "
            "ray); false: it leaves them as they are");
    s.Field("driven_weight", &O::driven_weight, pos, "", "a footprint pass");
    s.Field("bumper_weight", &O::bumper_weight, pos, "", "a bumper hit");
    s.Field("stall_weight", &O::stall_weight, pos, "", "a stall or stuck event");
    s.Field("max_weight", &O::max_weight, pos, "", "cap of accumulated weight; at least every source weight");
    s.Field("hit_floor_probability", &O::hit_floor_probability, unit, "", "a hit cell reads at least this");
    s.Field("hit_clear_probability", &O::hit_clear_probability, unit, "",
            "driving over clears a hit once `S/W` is below this");
    s.Field("full_confidence_weight", &O::full_confidence_weight, pos, "", "weight of full confidence");
    s.Field("stereo_max_range_m", &O::stereo_max_range_m, pos, "m",
            "stereo labels farther from the vehicle are ignored");
    s.Retired("ir_forward_m", "the IR rays start at the robot's IR mounts (sensors.ir of the vehicle file)");
    s.Retired("ir_lateral_m", "the IR rays start at the robot's IR mounts (sensors.ir of the vehicle file)");
    s.Rules([](const O& o, const SettingsRules& r) {
      const double strongest = std::max({o.stereo_weight, o.learned_near_weight, o.learned_far_weight,
                                         o.infrared_weight, o.driven_weight, o.bumper_weight, o.stall_weight});
      r.Require(o.max_weight >= strongest,
                fmt::format("max_weight ({}) must be at least the largest source weight ({})", o.max_weight, strongest));
    });
    return s;
  }();
  return s;
}

const Settings<CostMapOptions>& CostMapOptions::Declaration() {
  using O = CostMapOptions;
  static const Settings<O> s = [] {
    const Range nonneg = Range::NonNegative();
    Settings<O> s("planner.cost_map", "how the world model becomes a cost map");
    s.Field("unknown_cost", &O::unknown_cost, nonneg, "1/m", "cost of never-observed cells");
    s.Field("cost_per_probability", &O::cost_per_probability, nonneg, "1/m",
            "cost per unit of obstacle probability above `free_probability` (below lethal)");
    s.Field("free_probability", &O::free_probability, Range::Closed(0.0, 1.0), "",
            "observed cells at or under it cost nothing, so ground read through label noise costs no more than "
            "unknown ground (see the cost measure); 0: off; at most `lethal_probability`");
    s.Field("lethal_probability", &O::lethal_probability, Range::LeftOpen(0.0, 1.0), "", "at or above: lethal");
    s.Field("lethal_inflation_m", &O::lethal_inflation_m, nonneg, "m", "lethal growth (half the width)");
    s.Field("cost_inflation_m", &O::cost_inflation_m, nonneg, "m", "decaying cost out to this radius");
    s.Field("inflation_cost", &O::inflation_cost, nonneg, "1/m", "cost at the lethal edge");
    s.Field("probe_cost", &O::probe_cost, nonneg, "1/m",
            "cost of a sensed-only obstacle at even odds of it being passable (scaled by the odds the learner "
            "reports), which the `probing` learning component probes instead of treating as lethal; 0: lethal "
            "(planner/planner.yaml sets 6; a run without `probing`, as geometry and oracle mode are, uses 0; see the "
            "cost measure)");
    s.Field("probe_crossing_cost_m", &O::probe_crossing_cost_m, nonneg, "m",
            "with `probe_cost` > 0: added path cost of one crossing of a sensed-only obstacle at even odds (scaled "
            "by the same odds), whatever its depth, paid half going in and half coming out; 0: off (see the cost "
            "measure)");
    s.Field("probe_measured", &O::probe_measured,
            "with `probe_cost` > 0: probe a sensed-only obstacle whose cell's own stereo points say obstacle too; "
            "false: it costs `measured_probe_factor` times `probe_cost` (lethal with the factor 0), and only what "
            "appearance alone calls an obstacle is probed at `probe_cost`");
    s.Field("measured_probe_factor", &O::measured_probe_factor, nonneg, "",
            "with `probe_measured` false: a sensed-only obstacle whose cell's own stereo points say obstacle costs "
            "this times `probe_cost` and is probed only when every other way is dearer; 0: lethal");
    s.Field("measured_depth_m", &O::measured_depth_m, nonneg, "m",
            "with `measured_probe_factor` > 0: never-observed cells within this distance of a measured obstacle "
            "(in cell steps through unknown cells) cost what it costs, since a face stereo measured hides what "
            "lies behind it; 0: off");
    s.Field("measured_depth_felt_only", &O::measured_depth_felt_only,
            "with `measured_depth_m` > 0: the depth goes on only from obstacles the vehicle has felt (a hit, or a "
            "model whose experience says obstacle); false: from every measured obstacle");
    s.Field("probe_relief", &O::probe_relief,
            "with `probe_cost` > 0: probe a sensed-only obstacle whose cell's own stereo points are mostly relief "
            "(a face too steep to climb, a drop: the world model's relief mark); false: such an obstacle is lethal");
    s.Retired("vehicle_length_m", "the footprint is the robot's: body.length_m of the vehicle file");
    s.Retired("vehicle_width_m", "the footprint is the robot's: body.width_m of the vehicle file");
    s.Rules([](const O& o, const SettingsRules& r) {
      r.Require(o.free_probability <= o.lethal_probability,
                fmt::format("free_probability ({}) must not exceed lethal_probability ({})", o.free_probability,
                            o.lethal_probability));
      r.Require(o.measured_probe_factor == 0.0 || !o.probe_measured,
                fmt::format("measured_probe_factor ({}) prices measured obstacles apart, which needs probe_measured "
                            "false (with true they are probed at probe_cost like any other)",
                            o.measured_probe_factor));
      r.Require(o.measured_depth_m == 0.0 || o.measured_probe_factor > 0.0,
                fmt::format("measured_depth_m ({}) extends a priced measured obstacle, which needs "
                            "measured_probe_factor > 0 and probe_measured false",
                            o.measured_depth_m));
    });
    return s;
  }();
  return s;
}

const Settings<OmplPlannerOptions>& OmplPlannerOptions::Declaration() {
  using O = OmplPlannerOptions;
  static const Settings<O> s = [] {
    const Range pos = Range::Positive();
    Settings<O> s("planner.ompl", "the OMPL planner and its post-processing");
    s.Choice("planner", &O::planner, {"rrtstar", "informed_rrtstar", "bitstar", "abitstar", "grid"},
             "the planner (`grid`: the refined grid path, for comparison)");
    s.Field("budget_iterations", &O::budget_iterations, Range::Closed(1, 1e9), "iterations",
            "planner-loop iterations per plan (termination checks, never wall time)");
    s.Choice("heuristic", &O::heuristic, {"coarse_grid", "euclidean"}, "cost-to-go heuristic");
    s.Field("coarse_resolution_m", &O::coarse_resolution_m, pos, "m", "coarse heuristic cell");
    s.Field("samples_per_batch", &O::samples_per_batch, Range::Closed(1, 1e7), "samples", "BIT*/ABIT* batch size");
    s.Field("corridor_fraction", &O::corridor_fraction, Range::Closed(0.0, 1.0), "",
            "share of samples from the coarse optimum's corridor");
    s.Field("corridor_slack", &O::corridor_slack, Range::NonNegative(), "",
            "corridor: coarse cost within (1 + slack) of the optimum");
    s.Field("rewire_factor", &O::rewire_factor, pos, "", "RRT*-family rewiring factor");
    s.Field("refine", &O::refine, "run `RefinePath` after OMPL (cost-aware shortcuts that only lower cost)");
    s.Field("refine_rounds", &O::refine_rounds, Range::Closed(0, 1000), "",
            "relaxation rounds (step halves each round)");
    s.Field("refine_max_segment_m", &O::refine_max_segment_m, pos, "m",
            "segments are split to this before relaxing");
    s.Field("seed", &O::seed, Range::Closed(0, 2e9), "", "replaced by the world's seed in a run");
    return s;
  }();
  return s;
}

const Settings<ReplannerOptions>& ReplannerOptions::Declaration() {
  using O = ReplannerOptions;
  static const Settings<O> s = [] {
    const Range pos = Range::Positive();
    Settings<O> s("planner.replanner", "when to plan");
    s.Field("cycle_period_s", &O::cycle_period_s, pos, "s", "re-validation (and cost map rebuild) period");
    s.Field("replan_period_s", &O::replan_period_s, pos, "s", "periodic replan");
    s.Field("cost_increase_fraction", &O::cost_increase_fraction, Range::NonNegative(), "",
            "remainder cost rise that replans at once");
    s.Field("retry_period_s", &O::retry_period_s, pos, "s", "retry after a failed plan");
    return s;
  }();
  return s;
}

const Settings<PathFollowerOptions>& PathFollowerOptions::Declaration() {
  using O = PathFollowerOptions;
  static const Settings<O> s = [] {
    const Range pos = Range::Positive(), nonneg = Range::NonNegative();
    Settings<O> s("planner.follower", "pure pursuit for the skid-steer drive");
    s.Field("lookahead_m", &O::lookahead_m, pos, "m", "pure-pursuit lookahead");
    s.Field("max_speed_mps", &O::max_speed_mps, pos, "m/s",
            "top speed, at most the robot's (`drive.max_speed_mps` of the vehicle file)", "the robot's");
    s.Field("turn_in_place_rad", &O::turn_in_place_rad, Range::Closed(0.0, 3.15), "rad",
            "heading error that starts a turn in place");
    s.Field("turn_in_place_rate_radps", &O::turn_in_place_rate_radps, pos, "rad/s", "turn-in-place yaw rate");
    s.Field("max_yaw_rate_radps", &O::max_yaw_rate_radps, pos, "rad/s", "yaw rate cap while driving");
    s.Field("goal_slow_distance_m", &O::goal_slow_distance_m, nonneg, "m", "ramp down within this of the path end");
    s.Field("min_speed_mps", &O::min_speed_mps, nonneg, "m/s", "floor of that ramp; at most the top speed");
    s.Field("slow_cost", &O::slow_cost, pos, "1/m", "cell cost that halves the speed");
    s.Field("slow_window_m", &O::slow_window_m, nonneg, "m", "look this far ahead for costs");
    s.Field("turn_clearance_m", &O::turn_clearance_m, Range::Closed(0.0, 3.0), "m",
            "a turn in place needs the nearest obstacle this far from the centre; nearer, the vehicle first "
            "moves forward or back, straight or on an arc, to gain it; 0: turns anywhere");
    s.Retired("track_width_m", "the wheel track is the robot's: drive.track_width_m of the vehicle file");
    s.Rules([](const O& o, const SettingsRules& r) {
      if (o.max_speed_mps) {
        r.Require(o.min_speed_mps <= *o.max_speed_mps,
                  fmt::format("min_speed_mps ({}) must not exceed max_speed_mps ({})", o.min_speed_mps,
                              *o.max_speed_mps));
      }
    });
    return s;
  }();
  return s;
}

const Settings<ReflexOptions>& ReflexOptions::Declaration() {
  using O = ReflexOptions;
  static const Settings<O> s = [] {
    const Range pos = Range::Positive(), nonneg = Range::NonNegative();
    Settings<O> s("planner.reflexes", "bumper, IR and stuck reflexes");
    s.Field("backup_distance_m", &O::backup_distance_m, pos, "m", "distance backed up after a hit");
    s.Field("backup_speed_mps", &O::backup_speed_mps, pos, "m/s", "backing speed, at most the robot's top speed");
    s.Field("backup_timeout_s", &O::backup_timeout_s, pos, "s", "stop backing after this long");
    s.Field("hit_beyond_bumper_m", &O::hit_beyond_bumper_m, nonneg, "m",
            "hit point beyond the robot's bumper face (`body.length_m` / 2 ahead of the footprint centre)");
    s.Field("hit_half_width_m", &O::hit_half_width_m, nonneg, "m", "cells marked either side of it");
    s.Field("ir_slow_m", &O::ir_slow_m, nonneg, "m", "IR range that starts slowing");
    s.Field("ir_stop_m", &O::ir_stop_m, nonneg, "m", "IR range that stops; at most `ir_slow_m`");
    s.Field("stuck_time_s", &O::stuck_time_s, pos, "s", "no progress this long = stuck");
    s.Field("stuck_progress_m", &O::stuck_progress_m, pos, "m", "progress that resets the stuck timer");
    s.Field("stuck_turn_rad", &O::stuck_turn_rad, pos, "rad",
            "turning in place, a heading change this large resets the stuck timer too");
    s.Field("stall_current_a", &O::stall_current_a, pos, "A", "motor current of a stall");
    s.Field("stall_speed_mps", &O::stall_speed_mps, pos, "m/s", "a stall is slower than this");
    s.Field("stall_time_s", &O::stall_time_s, pos, "s", "high current and low speed this long = stall");
    s.Retired("hit_ahead_m", "the hit point lies hit_beyond_bumper_m beyond the robot's bumper face");
    s.Rules([](const O& o, const SettingsRules& r) {
      r.Require(o.ir_stop_m <= o.ir_slow_m,
                fmt::format("ir_stop_m ({}) must not exceed ir_slow_m ({})", o.ir_stop_m, o.ir_slow_m));
    });
    return s;
  }();
  return s;
}

const Settings<NavigatorOptions>& NavigatorOptions::Declaration() {
  using O = NavigatorOptions;
  static const Settings<O> s = [] {
    const Range pos = Range::Positive();
    Settings<O> s("planner.navigator", "the run");
    s.Field("goal_tolerance_m", &O::goal_tolerance_m, pos, "m",
            "the goal circle's radius; a course replaces it with its own goal_tolerance_m");
    s.Field("arrival_margin_m", &O::arrival_margin_m, Range::NonNegative(), "m",
            "arrival is declared only this much inside the goal circle, plus arrival_sigmas: the GPS bias "
            "budget the pose filter cannot see (docs/course.md)");
    s.Field("arrival_sigmas", &O::arrival_sigmas, Range::NonNegative(), "",
            "and this many times the pose estimate's own position sigma further inside");
    s.Field("time_limit_s", &O::time_limit_s, pos, "s", "the run ends after this much simulation time");
    s.Field("driven_mark_every_m", &O::driven_mark_every_m, pos, "m", "footprint marking spacing");
    s.Field("tip_angle_deg", &O::tip_angle_deg, Range::LeftOpen(0, 180), "deg",
            "INS tilt (body up axis from the vertical) beyond which the vehicle counts as tipping");
    s.Field("tip_time_s", &O::tip_time_s, Range::NonNegative(), "s",
            "tilted past `tip_angle_deg` this long = tipped: the run ends");
    s.Field("felt_radius_m", &O::felt_radius_m, Range::NonNegative(), "m",
            "with probing, a bumper hit, stall or stuck push also makes felt (lethal) every sensed obstacle cell "
            "within this radius of it, not only its own cell: the obstacle stereo saw there is the one the "
            "vehicle felt; 0: its own cell only");
    return s;
  }();
  return s;
}

const Settings<PlannerOptions>& PlannerOptions::Declaration() {
  static const Settings<PlannerOptions> s = [] {
    Settings<PlannerOptions> s("planner", "the planner layer");
    s.Section(&PlannerOptions::world_model);
    s.Section(&PlannerOptions::cost_map);
    s.Section(&PlannerOptions::ompl);
    s.Section(&PlannerOptions::replanner);
    s.Section(&PlannerOptions::follower);
    s.Section(&PlannerOptions::reflexes);
    s.Section(&PlannerOptions::navigator);
    return s;
  }();
  return s;
}

const SettingsFile& PlannerFile() {
  static const SettingsFile file("planner file (planner/planner.yaml)",
                                 {{"planner", "the planner layer: planner/planner_options.h"}});
  return file;
}

void WorldModelOptions::Validate() const { Declaration().Validate(*this); }
void CostMapOptions::Validate() const { Declaration().Validate(*this); }

CostMapOptions CostMapOptions::AtPassableProbability(double passable_p) const {
  if (!(passable_p > 0.0 && passable_p < 1.0)) {
    throw std::invalid_argument(fmt::format("AtPassableProbability: p ({}) must lie in (0, 1)", passable_p));
  }
  CostMapOptions o = *this;
  const double odds_against = (1.0 - passable_p) / passable_p;
  o.probe_cost *= odds_against;
  o.probe_crossing_cost_m *= odds_against;
  return o;
}
void OmplPlannerOptions::Validate() const { Declaration().Validate(*this); }
void ReplannerOptions::Validate() const { Declaration().Validate(*this); }
void PathFollowerOptions::Validate() const { Declaration().Validate(*this); }
void ReflexOptions::Validate() const { Declaration().Validate(*this); }
void NavigatorOptions::Validate() const { Declaration().Validate(*this); }
void PlannerOptions::Validate() const { Declaration().Validate(*this); }

void PathFollowerOptions::CheckFor(const RobotDescription& robot) const {
  const double top = robot.drive.max_speed_mps;
  const SettingsRules r(Declaration().path() + ": ");
  if (max_speed_mps) {
    r.Require(*max_speed_mps <= top, fmt::format("max_speed_mps ({}) must not exceed the robot's top speed "
                                                 "(drive.max_speed_mps of the vehicle file: {})",
                                                 *max_speed_mps, top));
  }
  const double speed = max_speed_mps.value_or(top);
  r.Require(min_speed_mps <= speed,
            fmt::format("min_speed_mps ({}) must not exceed the top speed ({})", min_speed_mps, speed));
}

void ReflexOptions::CheckFor(const RobotDescription& robot) const {
  const SettingsRules r(Declaration().path() + ": ");
  r.Require(backup_speed_mps <= robot.drive.max_speed_mps,
            fmt::format("backup_speed_mps ({}) must not exceed the robot's top speed (drive.max_speed_mps of the "
                        "vehicle file: {})",
                        backup_speed_mps, robot.drive.max_speed_mps));
}

void PlannerOptions::CheckFor(const RobotDescription& robot) const {
  follower.CheckFor(robot);
  reflexes.CheckFor(robot);
}

PlannerOptions PlannerOptions::FromYaml(YamlMap& planner_section) {
  return Declaration().FromSection(planner_section);
}

PlannerOptions PlannerOptions::LoadFile(const std::string& path) {
  YamlMap root = PlannerFile().Load(path);
  return Declaration().FromParent(root);
}

}  // namespace lagr::planner
