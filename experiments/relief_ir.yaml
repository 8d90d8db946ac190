# Relief obstacles kept off clear IR rays (planners/ir_spares_relief.yaml);
# kept off them and made lethal instead of probed (planners/no_probe_relief.yaml);
# and kept off them with turns in place that wait for room, 0.7 m
# (planners/ir_spares_relief_turn_clear.yaml) and 1.3 m
# (planners/ir_spares_relief_turn_clear_wide.yaml); against learn as shipped, on
# the relief worlds where the rays erased faces and drops: `ford` (a ditch
# crossed at a ford) and `ridge` (a ridge with 35 deg faces), seeds 1..5,
# three runs each. What it measures: how often the vehicle tips
# (results.json `tipped`), and whether run times and the learning goals hold
# (docs/RESULTS.md, Terrain that is not flat).
#
#   lagr sweep experiments/relief_ir.yaml --out out/relief_ir
name: relief_ir
worlds: [ford, ridge]
modes:
  - learn
  - {name: learn-ir-spares-relief, preset: learn, planner: planners/ir_spares_relief.yaml}
  - {name: learn-no-probe-relief, preset: learn, planner: planners/no_probe_relief.yaml}
  - {name: learn-ir-spares-relief-turn-clear, preset: learn, planner: planners/ir_spares_relief_turn_clear.yaml}
  - {name: learn-ir-spares-relief-turn-clear-wide, preset: learn, planner: planners/ir_spares_relief_turn_clear_wide.yaml}
seeds: {from: 1, to: 5}
runs: 3
timeout_s: 3600
