# low_barrier: the navigator-in-world test's world (tests/course/navigator_in_world_test.cc).
# Flat dirt, 40 m x 30 m; start and goal 20 m apart along east; across the
# straight line at x = 0 a low concrete kerb (y -1 .. 0.5), 1.5 m long and 0.27 m high: under
# the IR rangers' 0.30 m mount height, so only the front bumper (0.15-0.25 m)
# can find it, and too high for the 0.2 m wheels to climb.
name: low_barrier
description: Flat dirt with a 1.5 m long, 0.27 m high kerb across the straight line from start to goal.
terrain:
  min: [-20, -15]
  max: [20, 15]
  resolution_m: 0.2
  base_material: dirt
obstacles:
  - {kind: wall, name: kerb, from: [0, -1], to: [0, 0.5], height_m: 0.27, thickness_m: 0.3}
course:
  start: [-10, 0]
  start_yaw_deg: 0
  goal: [10, 0]
  goal_tolerance_m: 1.0
  time_limit_s: 150
  seed: 5
