# expect: :4:52: obstacles[0].canopy_radius_m: unknown key (expected one of: kind, name, material, position, yaw_deg, size)
terrain: {min: [-10, -10], max: [10, 10]}
obstacles:
  - {kind: box, position: [0, 4], size: [1, 1, 1], canopy_radius_m: 2}
course: {start: [-5, 0], goal: [5, 0]}
