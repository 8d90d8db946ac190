# expect: :3:1: obstacle: unknown key (expected one of: name, description, materials, terrain, vegetation, obstacles, course, faults)
terrain: {min: [-10, -10], max: [10, 10]}
obstacle:
  - {kind: box, position: [0, 3], size: [1, 1, 1]}
course: {start: [-5, 0], goal: [5, 0]}
