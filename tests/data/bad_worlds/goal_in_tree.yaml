# expect: :7:3: course.goal: (5.2, 0) is inside or too close to obstacle 'elm': 0.00 m from it, needs at least 0.45 m (vehicle half-width 0.35 m + 0.1 m)
terrain: {min: [-10, -10], max: [10, 10]}
obstacles:
  - {kind: tree, name: elm, position: [5, 0], trunk_diameter_m: 0.6}
course:
  start: [-5, 0]
  goal: [5.2, 0]
