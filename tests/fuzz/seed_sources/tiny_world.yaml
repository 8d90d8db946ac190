# The world of the memory file seed (tests/fuzz/make_seeds.sh): small, so the
# memory file of one short run is small too.
name: tiny
terrain: {min: [-6, -5], max: [6, 5], resolution_m: 0.2, base_material: field_grass}
vegetation:
  - {name: bushes, passable: false, polygon: [[0, 1], [2, 1], [2, 3], [0, 3]]}
obstacles:
  - {kind: bale, name: bale, position: [1, -2]}
course: {start: [-4, 0], goal: [4, 0], goal_tolerance_m: 1.0, time_limit_s: 1.2, seed: 5}
