# expect: :8:3: course.goal: (5, 0) is inside or too close to impassable vegetation 'thicket': 0.00 m from it, needs at least 0.45 m (vehicle half-width 0.35 m + 0.1 m)
terrain: {min: [-10, -10], max: [10, 10]}
vegetation:
  - {name: thicket, passable: false, polygon: [[3, -2], [7, -2], [7, 2], [3, 2]]}
  - {name: meadow, passable: true, polygon: [[-8, -2], [-2, -2], [-2, 2], [-8, 2]]}
course:
  start: [-5, 0]
  goal: [5, 0]
