# A failed probe felt over the obstacle around it: learn mode with
# `planner.navigator.felt_radius_m` 2 m (planners/felt_radius_2.yaml, else the
# shipped planner file), so that a bumper hit, stall or stuck push makes
# lethal every sensed obstacle cell within 2 m of it, not only its own. On
# `barrier` and `lane` (compare with attribution.yaml's `learn`, seeds 1..8)
# and on `tall-grass` (compare with probing.yaml's `learn`), whose passable
# grass must still be probed.
#
#   lagr sweep experiments/felt_radius.yaml --out out/felt_radius
name: felt_radius
worlds: [barrier, lane, tall-grass]
modes: [{name: learn-felt-2, preset: learn}]
seeds: {from: 1, to: 8}
runs: 3
timeout_s: 3600
course_options: {planner: planners/felt_radius_2.yaml}
