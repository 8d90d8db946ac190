# The learner scored against the true labels on courses it was not tuned on:
# four generated worlds of every family, of held-out generator seeds
# 1001..1004 (docs/worlds.md, "Generated worlds": seeds 1000..1999 are held
# out), each driven once by `lagr eval` in learn mode from an empty start:
# 20 cells. The summary gives, per family (`barrier-*`, ...) and over all,
# the IQM and its 95 % interval of percent correct, recall per class and
# balanced accuracy, beside the trivial baselines (docs/experiments.md,
# "Evaluation experiments"). `seeds` is the pixel sampling's seed; the drive
# is the world's own course seed. Its expectations are the goal of
# docs/evaluation.md (the paper's Table 5: 86 % correct overall) and the goals
# beyond stereo range on held-out courses: balanced accuracy at least 80 %,
# obstacle recall at least 70 % (medians over the 20 worlds).
#
#   lagr sweep experiments/heldout_eval.yaml --out out/heldout_eval
name: heldout_eval
task: eval
worlds:
  - {family: barrier, seeds: {from: 1001, to: 1004}}
  - {family: cul-de-sac, seeds: {from: 1001, to: 1004}}
  - {family: lane, seeds: {from: 1001, to: 1004}}
  - {family: grass, seeds: {from: 1001, to: 1004}}
  - {family: mixed, seeds: {from: 1001, to: 1004}}
seeds: [1]
timeout_s: 5400
expect:
  - {world: all, metric: percent_correct, at_least: 86, on: median}
  # The goal for courses the learner was not tuned on, beyond stereo range.
  - {world: all, metric: beyond_stereo_balanced_accuracy, at_least: 80, on: median}
  - {world: all, metric: beyond_stereo_obstacle_recall, at_least: 70, on: median}
