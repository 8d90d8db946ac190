# A failed probe felt over the obstacle around it: learn mode with
# `planner.navigator.felt_radius_m` 2 m (planners/felt_radius_2.yaml, else the
# shipped planner file), so that a bumper hit, stall or stuck push makes
# lethal every sensed obstacle cell within 2 m of it, not only its own,
# against learn as shipped (the summary pairs them by seed). On `barrier` and
# `lane`, and on `tall-grass`, whose passable grass must still be probed. The
# `learn` cells are those of attribution.yaml (barrier, lane) and probing.yaml
# (tall-grass): copy them in rather than run them again
# (experiments/results/felt_radius/ holds them so).
#
#   lagr sweep experiments/felt_radius.yaml --out out/felt_radius
name: felt_radius
worlds: [barrier, lane, tall-grass]
modes:
  - learn
  - {name: learn-felt-2, preset: learn, planner: planners/felt_radius_2.yaml}
seeds: {from: 1, to: 8}
runs: 3
timeout_s: 3600
