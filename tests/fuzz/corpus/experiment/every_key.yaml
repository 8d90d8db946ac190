name: every-key
description: every key an experiment file may hold
worlds: [quick, flat]
seeds: {from: 1, to: 3}
runs: 2
timeout_s: 600
modes:
  - learn
  - {name: geometry, seeds: [4, 5]}
  - {name: learn-no-probing}
course_options: {stereo: ideal, no_stereo: [2], render_threads: 2, trace: true, record: false, snapshots: 5, report: false,
                 shadows: true, exposure: auto, lighting: "09:00,15:00"}
expect:
  - {world: quick, mode: learn, metric: reached_goal_rate, at_least: 1.0}
  - {world: all, mode: learn, metric: time_ratio, baseline: geometry, run: 2, at_most: 0.9, on: ci_upper}
  - {world: flat, mode: learn, metric: probability_of_improvement, baseline: geometry, run: 2, at_least: 0.5}
  - {world: quick, mode: learn, metric: run2_over_run1, at_most: 1.0}
