# Pricing what lies behind a measured face: learn with
# planners/measured_depth_4.yaml and _2.yaml (cost_map.measured_depth_m 4 and 2: never-observed
# cells within that distance of a measured obstacle, through unknown cells, cost what it
# costs) against learn as shipped (planners/probe_measured_x10.yaml holds the
# shipped cost-map values) and geometry, paired by seed. Stereo sees the face
# of a bush wall or a stand of tall grass; the ground behind it is hidden, so
# without the depth a 4 m band of impassable grass is a metre of cost in front
# of cheap unknown ground and a probe through it looks cheaper than the long
# way round (`lane` seed 4, run 1: 504 s, 15 stuck pushes at the arm's dead
# end). On `barrier` and `lane`, where probing solid walls is learn's run-1
# loss, and `tall-grass`, whose passable grass stereo measures as an obstacle
# and which the depth must not close. The geometry and shipped cells are those
# of attribution.yaml and probe_measured.yaml: copy them in rather than run
# them again. The last mode takes the 2 m behind felt obstacles only
# (cost_map.measured_depth_felt_only), so that grass no probe has found out
# stays open. Its expectations are the learning goals.
#
#   lagr sweep experiments/measured_depth.yaml --out out/measured_depth
name: measured_depth
worlds: [barrier, lane, tall-grass]
modes:
  - geometry
  - {name: learn-probe-measured-x10, preset: learn, planner: planners/probe_measured_x10.yaml}
  - {name: learn-measured-depth-4, preset: learn, planner: planners/measured_depth_4.yaml}
  - {name: learn-measured-depth-2, preset: learn, planner: planners/measured_depth_2.yaml}
  - {name: learn-measured-depth-2-felt, preset: learn, planner: planners/measured_depth_2_felt.yaml}
seeds: {from: 1, to: 8}
runs: 3
timeout_s: 3600
expect:
  - {world: all, mode: learn-measured-depth-4, metric: reached_goal_rate, at_least: 1.0}
  - {world: barrier, mode: learn-measured-depth-4, metric: time_ratio, baseline: geometry, run: 3, at_most: 0.5}
  - {world: lane, mode: learn-measured-depth-4, metric: time_ratio, baseline: geometry, run: 3, at_most: 0.5}
  - {world: barrier, mode: learn-measured-depth-4, metric: time_ratio, baseline: geometry, run: 1, at_most: 1.1}
  - {world: lane, mode: learn-measured-depth-4, metric: time_ratio, baseline: geometry, run: 1, at_most: 1.1}
