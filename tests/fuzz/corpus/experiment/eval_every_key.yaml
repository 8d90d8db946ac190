name: eval-every-key
description: every key an experiment of task eval may hold
task: eval
worlds: [quick, {family: cul-de-sac, seeds: [1001, 1002]}]
seeds: {from: 1, to: 2}
timeout_s: 900
eval: {points_per_frame: all, features: no-color}
expect:
  - {world: all, metric: percent_correct, at_least: 80, on: ci_lower}
  - {world: cul-de-sac-*, mode: eval, metric: beyond_stereo_percent_correct, at_least: 50}
  - {world: quick, metric: obstacle_recall, at_most: 100, on: median}
  - {world: quick, metric: balanced_accuracy, at_least: 50, at_most: 100, on: ci_upper}
