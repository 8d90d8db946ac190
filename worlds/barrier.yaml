# barrier: after the paper's Test 7 (Shneier et al. §4.2, Fort Belvoir, Oct 2005).
#
# Layout (x east, y north; the course runs east):
#   start (-30, 1.5) in an open field  ->  goal (38, 1.5), 68 m straight.
#   Left (north) of and across the straight line: a block of bushes (brush,
#   x -12..28, y -4..36, reaching the north edge), crossed by one long winding
#   corridor (3 m wide, four lanes of 33 m joined at alternate ends), about
#   175 m from start to goal that way (shortest true path).
#   Right (south): a dirt road from near the start (south-west) along y = -12
#   to the goal, about 78 m that way.
#   The barrier: an orange fence, 0.7 m high (low enough to see the road over
#   it), from inside the bushes' south-west corner back to (-26, -6.5) near the
#   start. North of it is the bush side, south of it the road side; once past
#   its west end the robot is committed to one side.
name: barrier
description: >
  After the paper's Test 7: the straight line leads into bushes on the left whose
  only way through is a long winding corridor (about 175 m); a low orange fence
  separates that side from a road on the right that leads easily to the goal
  (about 78 m).
terrain:
  min: [-42, -26]
  max: [50, 36]
  resolution_m: 0.2
  base_material: field_grass
  noise: {amplitude_m: 0.1, wavelength_m: 15, octaves: 3, persistence: 0.5}
  regions:
    # The dirt road: a diagonal band from south-west of the start, then east, then up to the goal.
    - {material: road, polygon: [[-38, -6.5], [-22, -10], [-22, -14], [-38, -10.5]]}
    - {material: road, polygon: [[-22, -14], [40, -14], [40, -10], [-22, -10]]}
    - {material: road, polygon: [[36, -10], [40, -10], [40, 2], [36, 2]]}
    # Leaf litter on the corridor floor through the bushes.
    - {material: leaf_litter, polygon: [[-12, 0], [-4.5, 0], [-4.5, 3], [-12, 3]]}
    - {material: leaf_litter, polygon: [[-7.5, 0], [-4.5, 0], [-4.5, 33], [-7.5, 33]]}
    - {material: leaf_litter, polygon: [[-7.5, 30], [4.5, 30], [4.5, 33], [-7.5, 33]]}
    - {material: leaf_litter, polygon: [[1.5, 0], [4.5, 0], [4.5, 33], [1.5, 33]]}
    - {material: leaf_litter, polygon: [[1.5, 0], [13.5, 0], [13.5, 3], [1.5, 3]]}
    - {material: leaf_litter, polygon: [[10.5, 0], [13.5, 0], [13.5, 33], [10.5, 33]]}
    - {material: leaf_litter, polygon: [[10.5, 30], [22.5, 30], [22.5, 33], [10.5, 33]]}
    - {material: leaf_litter, polygon: [[19.5, 0], [22.5, 0], [22.5, 33], [19.5, 33]]}
    - {material: leaf_litter, polygon: [[19.5, 0], [28, 0], [28, 3], [19.5, 3]]}
vegetation:
  # The bushes: the block x -12..28, y -4..36 minus the corridor
  # entrance (x -12..-4.5, y 0..3) -> lane 1 (x -7.5..-4.5) up -> lane 2 (x 1.5..4.5) down
  # -> lane 3 (x 10.5..13.5) up -> lane 4 (x 19.5..22.5) down -> exit (x 19.5..28, y 0..3).
  - {name: bushes_south, passable: false, polygon: [[-12, -4], [28, -4], [28, 0], [-12, 0]], blade_height_m: 1.2, density_per_m2: 500}
  - {name: bushes_west, passable: false, polygon: [[-12, 3], [-7.5, 3], [-7.5, 36], [-12, 36]], blade_height_m: 1.3, density_per_m2: 500}
  - {name: bushes_north, passable: false, polygon: [[-7.5, 33], [28, 33], [28, 36], [-7.5, 36]], blade_height_m: 1.3, density_per_m2: 500}
  - {name: bushes_wall_1, passable: false, polygon: [[-4.5, 0], [1.5, 0], [1.5, 30], [-4.5, 30]], blade_height_m: 1.2, density_per_m2: 500}
  - {name: bushes_wall_2, passable: false, polygon: [[4.5, 3], [10.5, 3], [10.5, 33], [4.5, 33]], blade_height_m: 1.2, density_per_m2: 500}
  - {name: bushes_wall_3, passable: false, polygon: [[13.5, 0], [19.5, 0], [19.5, 30], [13.5, 30]], blade_height_m: 1.2, density_per_m2: 500}
  - {name: bushes_east, passable: false, polygon: [[22.5, 3], [28, 3], [28, 33], [22.5, 33]], blade_height_m: 1.2, density_per_m2: 500}
obstacles:
  # The artificial barrier: continuous orange fencing from inside the bushes'
  # south-west corner to near the start.
  - {kind: fence, name: barrier, from: [-11, -1.5], to: [-26, -6.5], height_m: 0.7}
  - {kind: tree, name: field_oak, position: [-35, 15], trunk_diameter_m: 0.5, trunk_height_m: 3.5, canopy_radius_m: 3.0}
  - {kind: tree, name: field_ash, position: [-22, 22], trunk_diameter_m: 0.4, trunk_height_m: 3.0, canopy_radius_m: 2.5}
  - {kind: tree, name: road_elm_1, position: [-5, -19], trunk_diameter_m: 0.4, trunk_height_m: 3.0, canopy_radius_m: 2.5}
  - {kind: tree, name: road_elm_2, position: [15, -19], trunk_diameter_m: 0.4, trunk_height_m: 3.0, canopy_radius_m: 2.5}
  - {kind: tree, name: east_maple, position: [44, 20], trunk_diameter_m: 0.45, trunk_height_m: 3.2, canopy_radius_m: 2.8}
  - {kind: rock, name: field_rock, position: [-36, -18], size: [1.0, 0.8, 0.5], yaw_deg: 20}
course:
  start: [-30, 1.5]
  start_yaw_deg: 0
  goal: [38, 1.5]
  goal_tolerance_m: 1.5
  time_limit_s: 600
  seed: 7
