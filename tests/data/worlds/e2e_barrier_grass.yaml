# e2e_barrier_grass: the learner's end-to-end test world (tests/course/
# learner_end_to_end_test.cc). A 16 m drive east over field grass; beside the
# route, from 2.5 m north of it, an orange fence 1 m high runs 20 m north-east, so its near
# end is within stereo range (6.5 m) while its far part is beyond it; 3 m to
# the south a patch of passable tall grass. Nothing blocks the straight line.
name: e2e_barrier_grass
description: >
  Drive east past a long orange fence (north) and a patch of tall grass (south).
terrain:
  min: [-15, -10]
  max: [20, 10]
  resolution_m: 0.2
  base_material: field_grass
  noise: {amplitude_m: 0.03, wavelength_m: 12, octaves: 2, persistence: 0.5}
vegetation:
  - {name: tall_grass, passable: true, material: tall_grass, polygon: [[-6, -6], [14, -6], [14, -3], [-6, -3]], blade_height_m: 0.8, density_per_m2: 250}
obstacles:
  - {kind: fence, name: barrier, from: [-5, 2.5], to: [15, 9], height_m: 1.0}
course:
  start: [-10, 0]
  start_yaw_deg: 0
  goal: [6, 0]
  goal_tolerance_m: 1.5
  time_limit_s: 60
  seed: 5
