# expect: :4:45: obstacles[0].path: give either 'path' or 'from' and 'to', not both
terrain: {min: [-10, -10], max: [10, 10]}
obstacles:
  - {kind: fence, from: [0, 3], to: [0, 6], path: [[1, 3], [1, 6]]}
course: {start: [-5, 0], goal: [5, 0]}
