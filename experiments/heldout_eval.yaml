# The learner scored against the true labels on courses it was not tuned on:
# four generated worlds of every family, of held-out generator seeds
# 1001..1004 (docs/worlds.md, "Generated worlds": seeds 1000..1999 are held
# out), each driven once by `lagr eval` in learn mode from an empty start:
# 20 cells. The summary gives, per family (`barrier-*`, ...) and over all,
# the IQM and its 95 % interval of percent correct, recall per class and
# balanced accuracy, beside the trivial baselines (docs/experiments.md,
# "Evaluation experiments"). `seeds` is the pixel sampling's seed; the drive
# is the world's own course seed. Its expectation is the goal of
# docs/evaluation.md (the paper's Table 5: 86 % correct overall); it has not
# been run yet.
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
