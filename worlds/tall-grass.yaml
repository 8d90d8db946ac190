# tall-grass: a 6 m deep band of tall grass (0.9 m, 300 blades/m^2, passable)
# across the straight line, flanked by brush walls: north to the terrain's
# edge, south to y = -34. Through the grass: 40 m. Round the south end of the
# brush: about 85 m. Stereo sees the grass as an obstacle (it stands 0.9 m
# above the ground); it is passable. Small tufts of the same grass lie in the
# start field.
name: tall-grass
description: >
  A shortcut through passable tall grass that stereo sees as an obstacle; the
  brush walls either side of it reach the north edge and far south, so the way
  round them (south) is more than twice as long.
terrain:
  min: [-32, -44]
  max: [32, 32]
  resolution_m: 0.2
  base_material: mown_grass
  noise: {amplitude_m: 0.06, wavelength_m: 12, octaves: 2, persistence: 0.5}
vegetation:
  - {name: shortcut_grass, passable: true, material: tall_grass, polygon: [[-3, -8], [3, -8], [3, 8], [-3, 8]], blade_height_m: 0.9, density_per_m2: 300}
  - {name: brush_north, passable: false, polygon: [[-3, 8], [3, 8], [3, 32], [-3, 32]], blade_height_m: 1.3, density_per_m2: 500}
  - {name: brush_south, passable: false, polygon: [[-3, -34], [3, -34], [3, -8], [-3, -8]], blade_height_m: 1.3, density_per_m2: 500}
  - {name: tuft_1, passable: true, polygon: [[-16, 5], [-14, 5], [-14, 7], [-16, 7]], blade_height_m: 0.8, density_per_m2: 250}
  - {name: tuft_2, passable: true, polygon: [[-13, -8], [-11, -8], [-11, -6], [-13, -6]], blade_height_m: 0.8, density_per_m2: 250}
  - {name: tuft_3, passable: true, polygon: [[-9, 2], [-7.5, 2], [-7.5, 3.5], [-9, 3.5]], blade_height_m: 0.8, density_per_m2: 250}
obstacles:
  - {kind: tree, name: west_oak, position: [-22, 18], trunk_diameter_m: 0.5, trunk_height_m: 3.5, canopy_radius_m: 3.0}
  - {kind: tree, name: east_oak, position: [20, -18], trunk_diameter_m: 0.5, trunk_height_m: 3.5, canopy_radius_m: 3.0}
course:
  start: [-20, 0]
  start_yaw_deg: 0
  goal: [20, 0]
  goal_tolerance_m: 1.5
  time_limit_s: 400
  seed: 9
