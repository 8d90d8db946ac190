# hills: rolling field grass, four smooth hills (assets/heightmaps/hills.png,
# made by make_heightmaps.py) and a gentle swell. The straight line (26 m)
# climbs over a hill 1.8 m high whose flanks reach about 21 deg; a valley
# south of it is gentler. Nothing is steeper than 25 deg: the whole terrain
# is traversable, but grades tilt the cameras and slow the vehicle.
name: hills
description: >
  Rolling grass hills, nothing steeper than about 21 degrees: every cell is
  traversable, but the straight line climbs and descends a 1.8 m hill, and
  slopes tilt the cameras and the vehicle.
terrain:
  min: [-23, -15]
  max: [23, 15]
  resolution_m: 0.2
  base_material: field_grass
  noise: {amplitude_m: 0.03, wavelength_m: 10, octaves: 2, persistence: 0.5}
  heightmap: {png: heightmaps/hills.png, height_scale_m: 2.5}
obstacles:
  - {kind: tree, name: oak, position: [-9, 8], trunk_diameter_m: 0.4, trunk_height_m: 3.0, canopy_radius_m: 2.5}
  - {kind: rock, position: [7, 6], yaw_deg: 30, size: [1.0, 0.7, 0.5]}
course:
  start: [-13, 0]
  start_yaw_deg: 0
  goal: [13, 0]
  goal_tolerance_m: 1.5
  time_limit_s: 240
  seed: 7
