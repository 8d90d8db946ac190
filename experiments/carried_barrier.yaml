# Models carried to new courses: on eight held-out barrier courses (generator
# seeds 1001..1008), run 1 starting from the learner's models of a course of
# the same family that it learned on (tuning seed 7, three runs), against run 1
# cold. 17 cells: one source course, eight cold and eight carried; hours on a
# 2-core machine. The summary's comparison learn-carried vs learn at run 1
# answers whether models learned there make run 1 here faster.
#
#   lagr sweep experiments/carried_barrier.yaml --out out/carried_barrier
name: carried_barrier
worlds: [{family: barrier, seeds: [7]}, {family: barrier, seeds: {from: 1001, to: 1008}}]
modes:
  - learn
  - {name: learn-carried, preset: learn, models_from: {world: barrier-7, mode: learn}}
seeds: [1]
runs: 3
timeout_s: 5400
expect:
  - {world: all, mode: learn-carried, metric: time_ratio, baseline: learn, run: 1, at_most: 1.0, on: ci_upper}
