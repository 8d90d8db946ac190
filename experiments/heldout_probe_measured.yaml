# The candidate default that prices measured obstacles
# (planners/probe_measured_x10.yaml: a sensed-only obstacle whose cell's own
# stereo points say obstacle costs ten times the probe cost instead of being
# probed at it; chosen on the hand-built `barrier`, `lane` and `tall-grass`
# at seeds 1..8) reported on courses it was never tuned on: eight `barrier`
# and eight `lane` worlds generated from held-out seeds 1001..1008
# (docs/worlds.md, "The seed split"), against learn as shipped and against
# geometry, three runs each at course seed 1. The `barrier` cells of `learn`
# and `geometry` are those of heldout_barrier.yaml: copy them in rather than
# run them again. Its expectations are the learning goals.
#
#   lagr sweep experiments/heldout_probe_measured.yaml --out out/heldout_probe_measured
name: heldout_probe_measured
worlds:
  - {family: barrier, seeds: {from: 1001, to: 1008}}
  - {family: lane, seeds: {from: 1001, to: 1008}}
modes:
  - geometry
  - learn
  - {name: learn-probe-measured-x10, preset: learn, planner: planners/probe_measured_x10.yaml}
seeds: [1]
runs: 3
timeout_s: 5400
expect:
  - {world: all, mode: learn-probe-measured-x10, metric: reached_goal_rate, at_least: 1.0}
  - {world: all, mode: learn-probe-measured-x10, metric: time_ratio, baseline: geometry, run: 3, at_most: 0.5, on: median}
  - {world: all, mode: learn-probe-measured-x10, metric: time_ratio, baseline: geometry, run: 1, at_most: 1.1}
