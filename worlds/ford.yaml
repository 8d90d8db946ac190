# ford: a ditch 1 m deep across the whole field (north edge to south edge,
# banks at 40 deg, 1.19 m each, a bed 1.6 m wide), crossed at a ford 5 m wide
# at y = -8.5 to -3.5 where the banks are 12 deg ramps (4.7 m each). The
# straight line (24 m) meets the ditch 6 m north of the ford; through the
# ford the way is about 29 m. The banks, the bed and the ford are the field's
# grass.
name: ford
description: >
  A ditch 1 m deep with 40-degree banks across the whole field, crossed at
  a ford 5 m wide with 12-degree ramps, 6 m south of the straight line. The
  banks look like the field: only their geometry (a drop) makes them an
  obstacle.
terrain:
  min: [-22, -15]
  max: [22, 15]
  resolution_m: 0.2
  base_material: field_grass
  noise: {amplitude_m: 0.05, wavelength_m: 12, octaves: 2, persistence: 0.5}
  ramps:
    # North of the ford (y = -3.5 to 15): down the west bank, up the east bank.
    - {start: [-2.0, 5.75], heading_deg: 0, length_m: 1.192, width_m: 18.5, slope_deg: -40}
    - {start: [0.808, 5.75], heading_deg: 0, length_m: 1.192, width_m: 18.5, slope_deg: 40}
    # South of the ford (y = -15 to -8.5).
    - {start: [-2.0, -11.75], heading_deg: 0, length_m: 1.192, width_m: 6.5, slope_deg: -40}
    - {start: [0.808, -11.75], heading_deg: 0, length_m: 1.192, width_m: 6.5, slope_deg: 40}
    # The ford (y = -8.5 to -3.5): 12-degree ramps down to the bed and up again.
    - {start: [-5.505, -6], heading_deg: 0, length_m: 4.705, width_m: 5, slope_deg: -12}
    - {start: [0.8, -6], heading_deg: 0, length_m: 4.705, width_m: 5, slope_deg: 12}
obstacles:
  - {kind: tree, name: willow, position: [4, 9], trunk_diameter_m: 0.4, trunk_height_m: 3.0, canopy_radius_m: 2.5}
course:
  start: [-12, 0]
  start_yaw_deg: 0
  goal: [12, 0]
  goal_tolerance_m: 1.5
  time_limit_s: 240
  seed: 6
