# expect: :6:3: course.start: (-5, 0.325) is inside or too close to obstacle 'barrier': 0.30 m from it, needs at least 0.45 m (vehicle half-width 0.35 m + 0.1 m)
terrain: {min: [-10, -10], max: [10, 10]}
obstacles:
  - {kind: fence, name: barrier, from: [-8, 0], to: [8, 0]}
course:
  start: [-5, 0.325]
  goal: [5, 5]
