# A probe priced by the crossing: learn mode with planners/probe_crossing_25.yaml
# (a sensed-only obstacle costs 2 per metre and 25 m a crossing at even odds,
# both scaled by the learner's odds, instead of 6 per metre) against learn as
# shipped (the summary pairs them by seed). On `barrier` and `lane`, where
# run 1 probes walls stereo sees only the face of, and on `tall-grass`, whose
# passable grass must still be probed. The `learn` cells are those of
# attribution.yaml (barrier, lane) and probing.yaml (tall-grass): copy them in
# rather than run them again (experiments/results/probe_crossing/ holds them so).
#
#   lagr sweep experiments/probe_crossing.yaml --out out/probe_crossing
name: probe_crossing
worlds: [barrier, lane, tall-grass]
modes:
  - learn
  - {name: learn-crossing-25, preset: learn, planner: planners/probe_crossing_25.yaml}
seeds: {from: 1, to: 8}
runs: 3
timeout_s: 3600
