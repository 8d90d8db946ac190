# The exact planner in learn mode: learn with planners/grid.yaml (8-connected
# A* over the cost map, then the same refinement), and with
# planners/grid_crossing_25.yaml (the same, and a probe priced by the
# crossing, as in probe_crossing.yaml), against learn as shipped (BIT* steered
# by the coarse cost-to-go), paired by seed. The coarse
# cost-to-go pools each 1 m cell's cheapest fine cell, so it does not see a
# thin band of sensed obstacle, which learn mode may cross at a probe cost:
# where BIT* has found only the way through, learn takes it whatever it costs.
# On `barrier` and `lane`, and on `tall-grass`, whose passable grass must
# still be probed. `geometry-grid` is the baseline with the grid planner:
# the run-1 goal compares learn with geometry, and a default planner changes
# both (its `geometry` cells are attribution.yaml's). The `learn` cells are those of attribution.yaml (barrier,
# lane) and probing.yaml (tall-grass): copy them in rather than run them
# again (experiments/results/grid_planner/ holds them so).
#
#   lagr sweep experiments/grid_planner.yaml --out out/grid_planner
name: grid_planner
worlds: [barrier, lane, tall-grass]
modes:
  - learn
  - {name: learn-grid, preset: learn, planner: planners/grid.yaml}
  - {name: learn-grid-crossing-25, preset: learn, planner: planners/grid_crossing_25.yaml}
  - {name: geometry-grid, preset: geometry, planner: planners/grid.yaml}
seeds: {from: 1, to: 8}
runs: 3
timeout_s: 3600
