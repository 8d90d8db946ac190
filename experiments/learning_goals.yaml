# The learning system's goals on `barrier` and `lane` over seeds 1..8, as
# expectations, for learn as shipped and for the candidate default that prices
# measured obstacles instead of probing them at the probe cost
# (planners/probe_measured_x10.yaml): run 3 at least twice as fast as
# geometry's run 3, with the interval's far end at 1.5x; run 3 at most half of
# run 1, its interval's upper end at most 0.7; every run 2 and 3 at the goal;
# and run 1 at most 1.1x geometry's (IQM of the per-seed ratios). The
# `geometry` and `learn` cells are those of attribution.yaml and the
# candidate's those of probe_measured.yaml: copy them in rather than run them
# again. `lagr sweep` exits 3 when a goal fails and names it.
#
#   lagr sweep experiments/learning_goals.yaml --out out/learning_goals
name: learning_goals
worlds: [barrier, lane]
modes:
  - geometry
  - learn
  - {name: learn-probe-measured-x10, preset: learn, planner: planners/probe_measured_x10.yaml}
seeds: {from: 1, to: 8}
runs: 3
timeout_s: 3600
expect:
  - {world: barrier, mode: learn, metric: time_ratio, baseline: geometry, run: 3, at_most: 0.5}
  - {world: barrier, mode: learn, metric: time_ratio, baseline: geometry, run: 3, at_most: 0.667, on: ci_upper}
  - {world: lane, mode: learn, metric: time_ratio, baseline: geometry, run: 3, at_most: 0.5}
  - {world: lane, mode: learn, metric: time_ratio, baseline: geometry, run: 3, at_most: 0.667, on: ci_upper}
  - {world: barrier, mode: learn, metric: run3_over_run1, at_most: 0.5}
  - {world: barrier, mode: learn, metric: run3_over_run1, at_most: 0.7, on: ci_upper}
  - {world: lane, mode: learn, metric: run3_over_run1, at_most: 0.5}
  - {world: lane, mode: learn, metric: run3_over_run1, at_most: 0.7, on: ci_upper}
  - {world: barrier, mode: learn, metric: reached_goal_rate, run: 2, at_least: 1.0}
  - {world: barrier, mode: learn, metric: reached_goal_rate, run: 3, at_least: 1.0}
  - {world: lane, mode: learn, metric: reached_goal_rate, run: 2, at_least: 1.0}
  - {world: lane, mode: learn, metric: reached_goal_rate, run: 3, at_least: 1.0}
  - {world: barrier, mode: learn, metric: time_ratio, baseline: geometry, run: 1, at_most: 1.1}
  - {world: lane, mode: learn, metric: time_ratio, baseline: geometry, run: 1, at_most: 1.1}
  - {world: barrier, mode: learn-probe-measured-x10, metric: time_ratio, baseline: geometry, run: 3, at_most: 0.5}
  - {world: barrier, mode: learn-probe-measured-x10, metric: time_ratio, baseline: geometry, run: 3, at_most: 0.667, on: ci_upper}
  - {world: lane, mode: learn-probe-measured-x10, metric: time_ratio, baseline: geometry, run: 3, at_most: 0.5}
  - {world: lane, mode: learn-probe-measured-x10, metric: time_ratio, baseline: geometry, run: 3, at_most: 0.667, on: ci_upper}
  - {world: barrier, mode: learn-probe-measured-x10, metric: run3_over_run1, at_most: 0.5}
  - {world: barrier, mode: learn-probe-measured-x10, metric: run3_over_run1, at_most: 0.7, on: ci_upper}
  - {world: lane, mode: learn-probe-measured-x10, metric: run3_over_run1, at_most: 0.5}
  - {world: lane, mode: learn-probe-measured-x10, metric: run3_over_run1, at_most: 0.7, on: ci_upper}
  - {world: barrier, mode: learn-probe-measured-x10, metric: reached_goal_rate, run: 2, at_least: 1.0}
  - {world: barrier, mode: learn-probe-measured-x10, metric: reached_goal_rate, run: 3, at_least: 1.0}
  - {world: lane, mode: learn-probe-measured-x10, metric: reached_goal_rate, run: 2, at_least: 1.0}
  - {world: lane, mode: learn-probe-measured-x10, metric: reached_goal_rate, run: 3, at_least: 1.0}
  - {world: barrier, mode: learn-probe-measured-x10, metric: time_ratio, baseline: geometry, run: 1, at_most: 1.1}
  - {world: lane, mode: learn-probe-measured-x10, metric: time_ratio, baseline: geometry, run: 1, at_most: 1.1}
