# What each component of the learning system is worth, on the two worlds where
# learning matters: the baseline (geometry), the learner without memory across
# runs (memory), the full system (learn) over 8 seeds; and the full system with
# one component taken away over 5 seeds each. The summary's attribution table
# gives, per world and over both, how much the last run's time rises without
# each component (paired by seed). Seeds 1..8 (not the worlds' own default
# seeds, 7 for barrier); docs/experiments.md. Takes hours: about 78 cells of
# 2-5 minutes each on a 2-core machine.
#
#   lagr sweep experiments/attribution.yaml --out out/attribution
#
# The learn-no-* and memory modes are component presets of `lagr course --mode`.
name: attribution
worlds: [barrier, lane]
seeds: {from: 1, to: 8}
runs: 3
timeout_s: 3600
modes:
  - geometry
  - memory
  - learn
  - {name: learn-no-memory, seeds: {from: 1, to: 5}}
  - {name: learn-no-far, seeds: {from: 1, to: 5}}
  - {name: learn-no-probing, seeds: {from: 1, to: 5}}
