# Probing only what appearance suggests: learn with planners/probe_appearance.yaml
# (cost_map.probe_measured false: a sensed-only obstacle that stereo measured
# in its own cell is lethal, as in the geometry baseline; what the learner's
# models alone call an obstacle is still probed) against learn as shipped,
# paired by seed, and the priced refinement (planners/probe_measured_x10.yaml:
# such a measured obstacle costs ten times the probe cost, so it is probed
# only when every way round is dearer; planners/probe_measured_x30.yaml
# thirty times). On `barrier` and `lane`, where probing solid walls is the
# whole of learn's run-1 loss and the learner's own false obstacles must still
# be probed open, and on `tall-grass`, whose passable grass stereo measures as
# an obstacle. The `learn` cells are those of attribution.yaml (barrier, lane)
# and probing.yaml (tall-grass): copy them in rather than run them again.
#
#   lagr sweep experiments/probe_measured.yaml --out out/probe_measured
name: probe_measured
worlds: [barrier, lane, tall-grass]
modes:
  - learn
  - {name: learn-probe-appearance, preset: learn, planner: planners/probe_appearance.yaml}
  - {name: learn-probe-measured-x10, preset: learn, planner: planners/probe_measured_x10.yaml}
  - {name: learn-probe-measured-x30, preset: learn, planner: planners/probe_measured_x30.yaml}
seeds: {from: 1, to: 8}
runs: 3
timeout_s: 3600
