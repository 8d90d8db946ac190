# lane: after the paper's Test 9 (Shneier et al. §4.1, Southwest Research
# Institute, San Antonio, Jan 2006): dry vegetation, little colour difference
# between vegetation and ground.
#
# Layout (x east, y north; the lane runs east, the goal is to the north-east):
#   start (0, 0) on a mown lane 4 m wide, flanked by bands of brush (4 m) with
#   trees; x 7..21: the lane divides into two parallel 3 m channels round a
#   brush island and rejoins; x 33..37: a crossing lane. Its north branch runs
#   34 m north, then turns east, straight at the goal, for 19 m (y 36..40) and
#   ends in impassable tall grass and brush at x 56..63, 11 m short of the
#   goal's easting (the end is far beyond stereo range from the crossing and
#   from the bend); inside the bend a large patch of impassable tall grass. Its
#   south stub is closed after 8 m. x 58..62: the lane reaches the open field;
#   on its left a patch of passable-looking but impassable tall grass; the goal
#   (74, 38) lies across the field to the north. Lane route about 105 m;
#   exploring the branch to its end and back adds about 100 m.
name: lane
description: >
  After the paper's Test 9: a mown lane through trees, brush and tall grass that
  splits into two channels and rejoins, crosses a lane whose branch toward the
  goal dead-ends in impassable brush and grass, and reaches an open field with a
  patch of impassable tall grass on its left; dry colours throughout.
materials:
  # Dry colours: vegetation and ground differ little in colour, more in intensity and texture.
  - {name: mown_grass, color: [0.53, 0.48, 0.34], color_jitter: 0.05}
  - {name: field_grass, color: [0.56, 0.50, 0.35], color_jitter: 0.06}
  - {name: tall_grass, color: [0.60, 0.53, 0.36], color_jitter: 0.06}
  - {name: brush, color: [0.40, 0.37, 0.26], color_jitter: 0.07}
  - {name: canopy, color: [0.36, 0.36, 0.23]}
  - {name: leaf_litter, color: [0.50, 0.42, 0.30]}
terrain:
  min: [-15, -30]
  max: [90, 55]
  resolution_m: 0.2
  base_material: field_grass
  noise: {amplitude_m: 0.12, wavelength_m: 18, octaves: 3, persistence: 0.5}
  regions:
    - {material: mown_grass, polygon: [[-5, -2], [62, -2], [62, 2], [-5, 2]]}
    - {material: mown_grass, polygon: [[7, 1.5], [21, 1.5], [21, 4.5], [7, 4.5]]}
    - {material: mown_grass, polygon: [[7, -4.5], [21, -4.5], [21, -1.5], [7, -1.5]]}
    - {material: mown_grass, polygon: [[33, 2], [37, 2], [37, 40], [33, 40]]}
    - {material: mown_grass, polygon: [[37, 36], [56, 36], [56, 40], [37, 40]]}
    - {material: mown_grass, polygon: [[33, -10], [37, -10], [37, -2], [33, -2]]}
vegetation:
  # Bands of brush that keep the lane a lane.
  - {name: behind_start, passable: false, polygon: [[-8, -6], [-5, -6], [-5, 6], [-8, 6]], blade_height_m: 1.2, density_per_m2: 450}
  - {name: north_band_1, passable: false, polygon: [[-5, 2], [7, 2], [7, 6], [-5, 6]], blade_height_m: 1.2, density_per_m2: 450}
  - {name: north_band_split, passable: false, polygon: [[7, 4.5], [21, 4.5], [21, 8.5], [7, 8.5]], blade_height_m: 1.2, density_per_m2: 450}
  - {name: north_band_2, passable: false, polygon: [[21, 2], [33, 2], [33, 6], [21, 6]], blade_height_m: 1.2, density_per_m2: 450}
  - {name: north_band_3, passable: false, polygon: [[37, 2], [58, 2], [58, 6], [37, 6]], blade_height_m: 1.2, density_per_m2: 450}
  - {name: south_band_1, passable: false, polygon: [[-5, -6], [7, -6], [7, -2], [-5, -2]], blade_height_m: 1.2, density_per_m2: 450}
  - {name: south_band_split, passable: false, polygon: [[7, -8.5], [21, -8.5], [21, -4.5], [7, -4.5]], blade_height_m: 1.2, density_per_m2: 450}
  - {name: south_band_2, passable: false, polygon: [[21, -6], [33, -6], [33, -2], [21, -2]], blade_height_m: 1.2, density_per_m2: 450}
  - {name: south_band_3, passable: false, polygon: [[37, -6], [62, -6], [62, -2], [37, -2]], blade_height_m: 1.2, density_per_m2: 450}
  - {name: split_island, passable: false, polygon: [[9, -1.5], [19, -1.5], [19, 1.5], [9, 1.5]], blade_height_m: 1.1, density_per_m2: 450}
  # The crossing lane's north branch and its east arm toward the goal: flanked
  # by brush, closed at the arm's end by impassable grass and brush.
  - {name: branch_west_band, passable: false, polygon: [[29, 6], [33, 6], [33, 44], [29, 44]], blade_height_m: 1.2, density_per_m2: 450}
  - {name: branch_east_band, passable: false, polygon: [[37, 6], [41, 6], [41, 36], [37, 36]], blade_height_m: 1.2, density_per_m2: 450}
  - {name: arm_south_band, passable: false, polygon: [[41, 32], [63, 32], [63, 36], [41, 36]], blade_height_m: 1.2, density_per_m2: 450}
  - {name: arm_north_band, passable: false, polygon: [[33, 40], [63, 40], [63, 44], [33, 44]], blade_height_m: 1.2, density_per_m2: 450}
  - {name: branch_end_grass, passable: false, material: tall_grass, polygon: [[56, 36], [60, 36], [60, 40], [56, 40]], blade_height_m: 1.0, density_per_m2: 1200}
  - {name: branch_end_brush, passable: false, polygon: [[60, 36], [63, 36], [63, 40], [60, 40]], blade_height_m: 1.3, density_per_m2: 450}
  - {name: goalward_grass, passable: false, material: tall_grass, polygon: [[41, 6], [55, 6], [55, 28], [41, 28]], blade_height_m: 1.0, density_per_m2: 1200}
  # The crossing lane's south stub, closed.
  - {name: stub_west_band, passable: false, polygon: [[29, -14], [33, -14], [33, -6], [29, -6]], blade_height_m: 1.2, density_per_m2: 450}
  - {name: stub_east_band, passable: false, polygon: [[37, -14], [41, -14], [41, -6], [37, -6]], blade_height_m: 1.2, density_per_m2: 450}
  - {name: stub_end, passable: false, polygon: [[33, -14], [37, -14], [37, -10], [33, -10]], blade_height_m: 1.2, density_per_m2: 450}
  # Where the lane meets the field: passable-looking tall grass on the left that is not traversable.
  - {name: lane_end_grass, passable: false, material: tall_grass, polygon: [[58, 2], [64, 2], [64, 12], [58, 12]], blade_height_m: 1.0, density_per_m2: 1200}
  # Passable tall grass in the field, off the direct way.
  - {name: field_grass_patch, passable: true, material: tall_grass, polygon: [[78, 10], [84, 10], [84, 18], [78, 18]], blade_height_m: 0.8, density_per_m2: 250}
obstacles:
  - {kind: tree, name: band_tree_n1, position: [2, 5], trunk_diameter_m: 0.4, trunk_height_m: 3.0, canopy_radius_m: 2.5}
  - {kind: tree, name: band_tree_n2, position: [14, 7], trunk_diameter_m: 0.4, trunk_height_m: 3.0, canopy_radius_m: 2.5}
  - {kind: tree, name: band_tree_n3, position: [26, 5], trunk_diameter_m: 0.45, trunk_height_m: 3.2, canopy_radius_m: 2.8}
  - {kind: tree, name: band_tree_n4, position: [46, 5], trunk_diameter_m: 0.4, trunk_height_m: 3.0, canopy_radius_m: 2.5}
  - {kind: tree, name: band_tree_s1, position: [4, -5], trunk_diameter_m: 0.4, trunk_height_m: 3.0, canopy_radius_m: 2.5}
  - {kind: tree, name: band_tree_s2, position: [17, -7], trunk_diameter_m: 0.35, trunk_height_m: 3.0, canopy_radius_m: 2.2}
  - {kind: tree, name: band_tree_s3, position: [28, -5], trunk_diameter_m: 0.4, trunk_height_m: 3.0, canopy_radius_m: 2.5}
  - {kind: tree, name: band_tree_s4, position: [50, -5], trunk_diameter_m: 0.45, trunk_height_m: 3.2, canopy_radius_m: 2.8}
  - {kind: tree, name: island_tree, position: [14, 0], trunk_diameter_m: 0.5, trunk_height_m: 3.5, canopy_radius_m: 3.0}
  - {kind: tree, name: branch_tree, position: [39, 18], trunk_diameter_m: 0.4, trunk_height_m: 3.0, canopy_radius_m: 2.5}
  - {kind: tree, name: field_tree, position: [84, 40], trunk_diameter_m: 0.5, trunk_height_m: 3.5, canopy_radius_m: 3.0}
  - {kind: tree, name: woodland_1, position: [10, 20], trunk_diameter_m: 0.5, trunk_height_m: 3.5, canopy_radius_m: 3.0}
  - {kind: tree, name: woodland_2, position: [20, -18], trunk_diameter_m: 0.5, trunk_height_m: 3.5, canopy_radius_m: 3.0}
course:
  start: [0, 0]
  start_yaw_deg: 0
  goal: [74, 38]
  goal_tolerance_m: 1.5
  time_limit_s: 600
  origin_latitude_deg: 29.4241
  origin_longitude_deg: -98.4936
  sun_azimuth_deg: 200
  sun_elevation_deg: 35
  seed: 11
