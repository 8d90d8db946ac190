# ridge: a grass ridge 2.5 m high across the straight line, faces at 35 deg
# (3.57 m each) and a crest 1 m wide, from the north edge of the terrain to
# y = -7; south of its end 8 m of flat field to the terrain's south edge.
# Straight line 24 m; round the ridge's south end about 32 m. Faces, crest
# and field are all field grass: only the geometry says the ridge is there.
name: ridge
description: >
  A grass ridge 2.5 m high with 35-degree faces across the straight line,
  reaching the north edge; the way round is 8 m of flat field at its south
  end. The faces look like the field: only their geometry makes them an
  obstacle.
terrain:
  min: [-22, -15]
  max: [22, 15]
  resolution_m: 0.2
  base_material: field_grass
  noise: {amplitude_m: 0.05, wavelength_m: 12, octaves: 2, persistence: 0.5}
  ramps:
    # West face up to the crest (x = -4.07 to -0.5), held at 2.5 m beyond.
    - {start: [-4.07, 4], heading_deg: 0, length_m: 3.57, width_m: 22, slope_deg: 35}
    # East face back down (x = 0.5 to 4.07), held at -2.5 m beyond: the sum is 0 again.
    - {start: [0.5, 4], heading_deg: 0, length_m: 3.57, width_m: 22, slope_deg: -35}
obstacles:
  - {kind: tree, name: oak, position: [-12, 9], trunk_diameter_m: 0.4, trunk_height_m: 3.0, canopy_radius_m: 2.5}
course:
  start: [-12, 0]
  start_yaw_deg: 0
  goal: [12, 0]
  goal_tolerance_m: 1.5
  time_limit_s: 240
  seed: 5
