# field: the first real course. About 60 m from start to goal across
# an open field of field grass. On the straight line: an orange plastic
# barrier, then a patch of passable tall grass; north of the line beyond the
# barrier a patch of bushes (impassable brush). A few trees and rocks at the
# edges give the cameras something to see.
name: field
description: >
  Open field, 60 m start to goal; an orange fence barrier across the straight
  line, passable tall grass on the line beyond it, impassable bushes to the north.
terrain:
  min: [-45, -30]
  max: [45, 30]
  resolution_m: 0.2
  base_material: field_grass
  noise: {amplitude_m: 0.15, wavelength_m: 16, octaves: 3, persistence: 0.5}
  regions:
    # A worn dirt track near the start.
    - material: dirt
      polygon: [[-34, -2], [-20, -2], [-20, 2], [-34, 2]]
vegetation:
  - name: bushes
    passable: false
    material: brush
    polygon: [[4, 5], [18, 4], [20, 12], [8, 15], [3, 11]]
    blade_height_m: 1.2
    density_per_m2: 600
  - name: tall_grass
    passable: true
    material: tall_grass
    polygon: [[8, -5], [18, -5], [18, 3], [8, 3]]
    blade_height_m: 0.8
    density_per_m2: 250
obstacles:
  # Orange plastic fencing across the straight line, 10 m wide, 1 m high:
  # the robot has to go round either end.
  - {kind: fence, name: barrier, from: [-8, -5], to: [-8, 5], height_m: 1.0}
  - {kind: tree, name: oak_n, position: [-15, 18], trunk_diameter_m: 0.5, trunk_height_m: 3.5, canopy_radius_m: 3.0}
  - {kind: tree, name: oak_s, position: [0, -20], trunk_diameter_m: 0.4, trunk_height_m: 3.0, canopy_radius_m: 2.5}
  - {kind: tree, name: maple, position: [24, 16], trunk_diameter_m: 0.35, trunk_height_m: 3.0, canopy_radius_m: 2.2}
  - {kind: rock, name: boulder, position: [-20, -12], size: [1.2, 0.9, 0.6], yaw_deg: 30}
  - {kind: bale, name: bale, position: [20, -14], yaw_deg: 15}
course:
  start: [-30, 0]
  start_yaw_deg: 0
  goal: [30, 0]
  goal_tolerance_m: 1.5
  time_limit_s: 300
  seed: 2
