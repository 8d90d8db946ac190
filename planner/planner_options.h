// PlannerOptions: every setting of the planner layer, decoded from the
// `planner:` section of a planner file (defaults: planner/planner.yaml; every
// key, unit, default and range: docs/planner.md). Plain structs with defaults,
// each setting declared once (tools/common/settings.h); Validate() throws
// ConfigError naming the key and the value.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "tools/common/settings.h"
#include "vehicle/interface/robot_description.h"

namespace lagr::planner {

// How evidence is fused into the world model (planner/world_model/world_model.h).
struct WorldModelOptions {
  double resolution_m = 0.2;
  double margin_m = 20.0;  // added around the course's start/goal box
  // Weight of one observation by source; the fused obstacle probability is the
  // weight-averaged probability of all observations of a cell.
  double stereo_weight = 1.0;
  double learned_near_weight = 0.5;
  double learned_far_weight = 0.15;
  // The learner's current stereo estimate of a cell (TraversabilityEvidence::
  // cell_estimates; world_model.h) weighs stereo_weight times this.
  double estimate_weight_scale = 1.0;
  // Far evidence alone never makes a cell more likely an obstacle than this
  // (below cost_map.lethal_probability: far classification raises cost, never blocks).
  double learned_far_max_probability = 0.6;
  double infrared_weight = 1.0;
  // Whether a clear IR ray clears a relief cell too (kReliefFlag: the foot of
  // a steep face, a drop's bank and bed, ground below the ray). false keeps the
  // rays off them: the map then holds more of the faces and drops, but on
  // `ford` the vehicle tipped more often (docs/planner.md, IR rays and relief).
  bool infrared_clears_relief = true;
  double driven_weight = 4.0;
  double bumper_weight = 40.0;
  double stall_weight = 40.0;
  // Accumulated weight is capped so old evidence fades and new evidence can
  // overturn it; bumper and stall weights are close to the cap, so a single hit
  // dominates a cell until the vehicle drives over it many times.
  double max_weight = 50.0;
  // A hit cell reads at least hit_floor_probability until driving over it has
  // brought its fused probability under hit_clear_probability.
  double hit_floor_probability = 0.9;
  double hit_clear_probability = 0.3;
  // A cell whose accumulated weight reaches this is fully confident.
  double full_confidence_weight = 4.0;
  double stereo_max_range_m = 8.0;  // stereo labels farther than this are ignored

  void Validate() const;
  static const Settings<WorldModelOptions>& Declaration();
};

// How the world model becomes a cost map (planner/planning/cost_map.h).
struct CostMapOptions {
  // Cost is added to 1 per metre driven: a path's cost = length + integral of cost.
  double unknown_cost = 0.1;           // optimistic, so run 1 heads straight for the goal
  double cost_per_probability = 6.0;   // cost per metre at obstacle probability 1 (below lethal)
  // Cells observed at or under this obstacle probability cost nothing, so
  // ground read through label noise (p ~ 0.02-0.1) costs no more than unknown
  // ground (cost_map.h). Off by default: at 0.15 lane's learn runs measured
  // worse (docs/planner.md).
  double free_probability = 0.0;
  double lethal_probability = 0.65;    // at or above: lethal, never planned through
  // Lethal cells grow by this radius (the footprint centre is planned as a point).
  // Default: half the vehicle width, so any opening wider than the vehicle stays open.
  double lethal_inflation_m = 0.35;
  // Beyond the lethal inflation a cost decays linearly from inflation_cost to 0
  // at this radius (default: the footprint's circumscribed radius, 0.69 m).
  double cost_inflation_m = 0.7;
  double inflation_cost = 3.0;
  // Sensed-only obstacles (p >= lethal_probability but not felt: no hit and
  // no felt model evidence, planner/world_model/world_model.h) cost this per metre instead
  // of being lethal, grown like lethal cells, so the planner probes them when
  // the way round is long enough: driving into tall grass teaches the learner
  // that it is traversable, a bump into brush that it is not. 0 makes them
  // lethal (the geometry baseline's rule, and what this struct defaults to);
  // planner/planner.yaml sets the value learn mode uses.
  double probe_cost = 0.0;
  // With probing, what one crossing of a sensed-only obstacle costs on top of
  // probe_cost per metre, at even odds (scaled by the same odds): the price of
  // a probe that fails (backing off and replanning) does not depend on how deep
  // the obstacle is, and stereo sees only the face of a wall. Paid in the
  // outermost cell ring of the grown obstacle, half going in and half coming
  // out. 0: off.
  double probe_crossing_cost_m = 0.0;
  // With probing, whether a sensed-only obstacle that stereo measured in the
  // cell itself (WorldModel::ObstacleIsMeasured: its own points an OBSTACLE
  // majority) is probed at probe_cost too. false (as shipped): it costs
  // measured_probe_factor times that, or is lethal as in the geometry
  // baseline with the factor 0, and only what the learner's appearance alone
  // calls an obstacle is probed at probe_cost.
  bool probe_measured = false;
  // With probe_measured false, what such a measured obstacle costs per metre,
  // as a multiple of probe_cost: it is probed only when every way round is
  // dearer still (a wall is not worth a probe beside an open way; the
  // learner's own false obstacles that close every way are). 0: lethal.
  double measured_probe_factor = 10.0;
  // With a measured obstacle priced apart (factor > 0), how far it is taken
  // to go on into never-observed cells: stereo sees the face of a bush wall
  // or a stand of tall grass, and the face hides what lies behind it, so
  // unknown cells within this many metres of a measured obstacle cell
  // (counted in cell steps through unknown cells, diagonals included) cost
  // what the measured cell costs. Without it a wall's face is a metre of cost
  // in front of cheap unknown ground, and a probe through it looks cheaper
  // than any long way round. 0: off.
  double measured_depth_m = 0.0;
  // With the depth, whether it goes on only from obstacles the vehicle has
  // felt (WorldModel::ObstacleIsFelt: a hit there, or a model whose
  // experience says obstacle) rather than from every measured one: stereo
  // measures passable tall grass as an obstacle too, and the depth would close
  // it before any probe found out; behind a wall the vehicle has pushed and
  // failed to pass, the rest of the wall is priced.
  bool measured_depth_felt_only = false;
  // With probing, whether a sensed-only relief obstacle (WorldModel::
  // ObstacleIsRelief: a face too steep to climb, a drop, by the cell's own
  // stereo points) is probed too. false: it is lethal. A probe finds out
  // whether what looks like an obstacle is passable; a bumper never feels a
  // drop, and driving onto a steep face or over a bank tips the vehicle.
  bool probe_relief = true;

  // These options for a learner that holds a sensed-only obstacle passable
  // with probability `passable_p` (in (0, 1)): probe_cost and
  // probe_crossing_cost_m scaled by the odds against it, (1 - p) / p (even
  // odds leave them as they are).
  CostMapOptions AtPassableProbability(double passable_p) const;

  void Validate() const;
  static const Settings<CostMapOptions>& Declaration();
};

// The OMPL planner and its post-processing (planner/planning/ompl_planner.h).
struct OmplPlannerOptions {
  std::string planner = "bitstar";  // rrtstar | informed_rrtstar | bitstar | abitstar | grid
  int budget_iterations = 5000;     // termination checks of the planner loop, never wall time
  std::string heuristic = "coarse_grid";  // cost-to-go: coarse_grid | euclidean
  double coarse_resolution_m = 1.0;       // cell of the coarse cost-to-go grid
  int samples_per_batch = 100;            // BIT*/ABIT* batch size
  // With coarse_grid: this share of samples comes from the corridor of points
  // whose coarse cost through them is within (1 + corridor_slack) of the coarse optimum.
  double corridor_fraction = 0.7;
  double corridor_slack = 0.1;
  double rewire_factor = 1.1;             // RRT*-family rewiring factor
  bool refine = true;  // cost-aware shortcut + vertex relaxation after OMPL (only accepts lower cost)
  int refine_rounds = 6;
  double refine_max_segment_m = 1.0;  // segments are split to at most this before relaxing
  int seed = 1;                       // overridden by the world's seed when a course runs

  void Validate() const;
  static const Settings<OmplPlannerOptions>& Declaration();
};

// When to plan (planner/planning/replanner.h).
struct ReplannerOptions {
  double cycle_period_s = 0.2;   // re-validate the current path this often
  double replan_period_s = 2.0;  // plan afresh this often even if nothing changed
  double cost_increase_fraction = 0.05;  // remaining-path cost rise that triggers a replan now
  double retry_period_s = 0.5;           // after a failed plan, try again this soon

  void Validate() const;
  static const Settings<ReplannerOptions>& Declaration();
};

// Pure pursuit for the skid-steer drive (planner/driving/path_follower.h).
// The wheel track and the top speed are the robot's (RobotDescription).
struct PathFollowerOptions {
  double lookahead_m = 1.2;
  // A top speed below the robot's; absent: the robot's (drive.max_speed_mps).
  std::optional<double> max_speed_mps;
  double turn_in_place_rad = 0.9;        // heading error above which the vehicle turns on the spot
  double turn_in_place_rate_radps = 1.2;
  double max_yaw_rate_radps = 1.5;
  double goal_slow_distance_m = 2.0;     // speed ramps down linearly within this of the goal
  double min_speed_mps = 0.2;            // floor of the ramps, so the vehicle arrives
  double slow_cost = 3.0;                // a cell cost at which speed is halved
  double slow_window_m = 2.0;            // how far ahead along the path costs slow the vehicle
  // A turn in place needs the nearest obstacle cell this far from the vehicle
  // centre (the body's corners swing out to its circumscribed radius); nearer,
  // the vehicle first makes the one-cell move, forward or back, straight or
  // on an arc, that gains most room (PathFollower). 0: it turns wherever it
  // stands.
  double turn_clearance_m = 0.0;

  void Validate() const;
  void CheckFor(const RobotDescription& robot) const;  // the top speed: see PlannerOptions
  static const Settings<PathFollowerOptions>& Declaration();
};

// Bumper, IR and stuck reflexes (planner/driving/reflexes.h).
struct ReflexOptions {
  double backup_distance_m = 1.0;
  double backup_speed_mps = 0.4;
  double backup_timeout_s = 6.0;     // give up backing after this long (blocked behind too)
  // The hit point lies this far beyond the robot's bumper face (the cell
  // of what the bumper touched, like the learner's bumper_ahead_m).
  double hit_beyond_bumper_m = 0.1;
  double hit_half_width_m = 0.3;     // cells this far either side of the hit point are marked
  double ir_slow_m = 1.0;            // an IR range under this slows the vehicle
  double ir_stop_m = 0.35;           // and under this stops it
  double stuck_time_s = 4.0;         // no progress for this long while commanded = stuck
  double stuck_progress_m = 0.25;
  // Turning in place is stuck too when, for stuck_time_s, the heading turned
  // less than this and the vehicle moved less than stuck_progress_m.
  double stuck_turn_rad = 0.2;
  // A stall: motor current at least stall_current_a while the vehicle, meant to
  // drive forward, moves slower than stall_speed_mps, for stall_time_s. (Current
  // alone is not enough: accelerating and pushing through tall grass draw it too.)
  double stall_current_a = 18.0;
  double stall_speed_mps = 0.1;
  double stall_time_s = 0.5;

  void Validate() const;
  void CheckFor(const RobotDescription& robot) const;  // the top speed: see PlannerOptions
  static const Settings<ReflexOptions>& Declaration();
};

// The run (planner/driving/navigator.h).
struct NavigatorOptions {
  double goal_tolerance_m = 1.0;     // a course sets the course's own (vehicle/onboard/onboard_stack.cc)
  // The robot declares arrival only within goal_tolerance_m minus a margin for
  // the error of its own pose estimate (docs/course.md "Arrival"): this fixed
  // part for what the filter cannot see (the GPS bias), plus arrival_sigmas
  // times the estimate's own position sigma (its covariance).
  double arrival_margin_m = 0.75;
  double arrival_sigmas = 3.0;
  double time_limit_s = 600.0;
  double driven_mark_every_m = 0.2;  // stamp the footprint as driven-over this often
  // Tipped: the INS tilt (the body's up axis from the vertical) past
  // tip_angle_deg for tip_time_s; the vehicle cannot go on and the run ends.
  // 60 deg lies well past the default body's static tipping angle (41 deg:
  // atan(track / 2 / cg height)) and any grade it can drive; the time lets a
  // bounce or a brief lurch over a ledge pass.
  double tip_angle_deg = 60.0;
  double tip_time_s = 2.0;
  // With probing (cost_map.probe_cost > 0): a hit also makes felt, so lethal,
  // the sensed obstacle cells within this radius of it; 0 = the hit cell only.
  double felt_radius_m = 0.0;

  void Validate() const;
  static const Settings<NavigatorOptions>& Declaration();
};

struct PlannerOptions {
  WorldModelOptions world_model;
  CostMapOptions cost_map;
  OmplPlannerOptions ompl;
  ReplannerOptions replanner;
  PathFollowerOptions follower;
  ReflexOptions reflexes;
  NavigatorOptions navigator;

  // Decodes a `planner:` mapping (the mapping itself, not its parent); absent
  // keys keep their defaults, unknown keys and bad values are errors.
  static PlannerOptions FromYaml(YamlMap& planner_section);
  // Loads the `planner:` section of a planner file (absent section = defaults).
  static PlannerOptions LoadFile(const std::string& path);
  void Validate() const;
  // The rules between these options and the robot they drive (the top speed):
  // throws ConfigError naming the keys of both files.
  void CheckFor(const RobotDescription& robot) const;
  static const Settings<PlannerOptions>& Declaration();
};

// The top-level sections of a planner file: `planner` alone.
const SettingsFile& PlannerFile();

}  // namespace lagr::planner
