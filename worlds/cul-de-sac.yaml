# cul-de-sac: a bush-walled pocket 22 m deep and 7 m wide whose mouth faces the
# start and which points straight at the goal, closed at its far end. From the
# mouth the end wall is 22 m away, beyond stereo range, so the pocket looks
# open until the robot is well inside. The way round (north or south of the
# pocket) is about 55 m against 50 m straight.
name: cul-de-sac
description: >
  A bush-walled pocket on the straight line, open toward the start and the goal
  direction, closed at its far end, which is visible as closed only from close up.
terrain:
  min: [-37, -25]
  max: [37, 25]
  resolution_m: 0.2
  base_material: field_grass
  noise: {amplitude_m: 0.08, wavelength_m: 14, octaves: 3, persistence: 0.5}
  regions:
    - {material: dirt, polygon: [[-10, -3.5], [12, -3.5], [12, 3.5], [-10, 3.5]]}
vegetation:
  - {name: pocket_north_wall, passable: false, polygon: [[-10, 3.5], [12, 3.5], [12, 7], [-10, 7]], blade_height_m: 1.3, density_per_m2: 500}
  - {name: pocket_south_wall, passable: false, polygon: [[-10, -7], [12, -7], [12, -3.5], [-10, -3.5]], blade_height_m: 1.3, density_per_m2: 500}
  - {name: pocket_end_wall, passable: false, polygon: [[12, -7], [16, -7], [16, 7], [12, 7]], blade_height_m: 1.3, density_per_m2: 500}
obstacles:
  - {kind: tree, name: end_oak, position: [18, 2], trunk_diameter_m: 0.5, trunk_height_m: 3.5, canopy_radius_m: 3.0}
  - {kind: tree, name: end_ash, position: [19, -4], trunk_diameter_m: 0.4, trunk_height_m: 3.0, canopy_radius_m: 2.5}
  - {kind: tree, name: north_elm, position: [0, 14], trunk_diameter_m: 0.4, trunk_height_m: 3.0, canopy_radius_m: 2.5}
  - {kind: rock, name: south_rock, position: [2, -13], size: [1.2, 1.0, 0.6]}
course:
  start: [-25, 0]
  start_yaw_deg: 0
  goal: [25, 0]
  goal_tolerance_m: 1.5
  time_limit_s: 400
  seed: 5
