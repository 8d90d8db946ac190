# Held-out barrier courses: eight worlds of the `barrier` family drawn from
# held-out generator seeds (1001..1008; docs/worlds.md, "Generated worlds"),
# learn against geometry, three runs each: 16 cells, hours on a 2-core machine.
# Its expectation is the goal for learn mode on new barrier courses -- run 3 at
# least twice as fast as geometry's run 3, the median over the courses -- and
# has not been measured yet.
#
#   lagr sweep experiments/heldout_barrier.yaml --out out/heldout_barrier
name: heldout_barrier
worlds: [{family: barrier, seeds: {from: 1001, to: 1008}}]
modes: [learn, geometry]
seeds: [1]
runs: 3
timeout_s: 5400
expect:
  - {world: all, mode: learn, metric: reached_goal_rate, at_least: 1.0}
  - {world: all, mode: learn, metric: time_ratio, baseline: geometry, run: 3, at_most: 0.5, on: median}
