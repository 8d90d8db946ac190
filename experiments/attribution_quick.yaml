# The ablation table of docs/RESULTS.md ("Ablations on quick") over seeds:
# every component preset on the small `quick` world (a 25 m course, an orange
# fence across the straight line closed to the north by bushes), 8 seeds,
# three runs each -- 72 cells of about half a minute each on a quiet 2-core
# machine. Its summary's attribution table says what each component adds on
# this course, with intervals; it is a small course, so it says little about
# courses where learning matters more (experiments/attribution.yaml).
#
#   lagr sweep experiments/attribution_quick.yaml --out out/attribution_quick
name: attribution_quick
worlds: [quick]
seeds: {from: 1, to: 8}
runs: 3
timeout_s: 3600
modes:
  - geometry
  - memory
  - learn
  - learn-no-memory
  - learn-no-appearance
  - learn-no-far
  - learn-no-probing
  - learn-no-experience
  - oracle
