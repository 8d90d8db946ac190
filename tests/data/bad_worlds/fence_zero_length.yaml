# expect: :4:19: obstacles[0].from: points 0 and 1 coincide: a fence panel needs a length
terrain: {min: [-10, -10], max: [10, 10]}
obstacles:
  - {kind: fence, from: [0, 4], to: [0, 4]}
course: {start: [-5, 0], goal: [5, 0]}
