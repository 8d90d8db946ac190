# The edge of a bank falling away marked steep (vehicles/steep_edge_0_4.yaml:
# perception.steep_edge_baseline_m 0.4, docs/learner.md "Banks' edges")
# against learn as shipped. On `ford` the map missed the upper 0.3 to 0.5 m of
# the ditch's banks (an image column crossing a bank obliquely follows it down
# as gentle ground) and the vehicle tipped in from the lip; at 0.4 m the
# default seeds 1..5 of `ford` tipped in 0 of 15 runs, against 3. This sweep
# asks whether it holds on the other relief worlds (`ridge`, `hills`) and
# costs nothing on the flat suite worlds where learning is measured
# (`barrier`, `lane`, `tall-grass`), seeds 1..5, three runs each: how often
# the vehicle tips (results.json `tipped`), run times, the learning goals.
#
#   lagr sweep experiments/steep_edge.yaml --out out/steep_edge
name: steep_edge
worlds: [ford, ridge, hills, barrier, lane, tall-grass]
modes:
  - learn
  - {name: learn-steep-edge, preset: learn, vehicle: vehicles/steep_edge_0_4.yaml}
seeds: {from: 1, to: 5}
runs: 3
timeout_s: 3600
expect:
  - {world: all, mode: learn-steep-edge, metric: reached_goal_rate, at_least: 1.0}
  - {world: all, mode: learn-steep-edge, metric: time_ratio, baseline: learn, run: 3, at_most: 1.1}
