# The CI sweep (tests/sweep_smoke/, tests/slurm/): the small `quick` world,
# two seeds, the full system against the baseline, two runs each -- four cells
# of about half a minute. Its expectations are course tests: loose enough to
# hold for these seeds, tight enough that a broken robot fails them.
#
#   lagr sweep experiments/smoke.yaml --out out/smoke
name: smoke
worlds: [quick]
modes: [learn, geometry]
seeds: [1, 2]
runs: 2
timeout_s: 900
expect:
  - {world: quick, mode: learn, metric: reached_goal_rate, at_least: 1.0}
  - {world: quick, mode: geometry, metric: reached_goal_rate, at_least: 1.0}
  - {world: quick, mode: learn, metric: run2_over_run1, at_most: 1.0, on: ci_upper}
  - {world: quick, mode: learn, metric: time_ratio, baseline: geometry, run: 2, at_most: 0.9, on: ci_upper}
  - {world: quick, mode: learn, metric: probability_of_improvement, baseline: geometry, run: 2, at_least: 0.75}
