# quick: a small course of 25 m with one barrier, quick enough for tests.
# An orange fence 8 m wide across the straight line, its north end closed by
# a patch of bushes, so the way round is by the fence's south end (about 27 m).
name: quick
description: >
  A 25 m course with one barrier: an orange fence across the straight line,
  closed to the north by bushes, passed by its south end.
terrain:
  min: [-25, -20]
  max: [25, 20]
  resolution_m: 0.2
  base_material: field_grass
  noise: {amplitude_m: 0.05, wavelength_m: 12, octaves: 2, persistence: 0.5}
vegetation:
  - {name: bushes, passable: false, polygon: [[-1, 3.5], [4, 3.5], [4, 9], [-1, 9]], blade_height_m: 1.2, density_per_m2: 500}
obstacles:
  - {kind: fence, name: barrier, from: [0, -4], to: [0, 4], height_m: 0.7}
  - {kind: tree, name: oak, position: [-8, 12], trunk_diameter_m: 0.4, trunk_height_m: 3.0, canopy_radius_m: 2.5}
course:
  start: [-12.5, 0]
  start_yaw_deg: 0
  goal: [12.5, 0]
  goal_tolerance_m: 1.5
  time_limit_s: 180
  seed: 3
