# expect: :5:3: course.goal: (15, 0) is outside the terrain [-10, 10] x [-10, 10] (with a 0.45 m margin)
terrain: {min: [-10, -10], max: [10, 10]}
course:
  start: [-5, 0]
  goal: [15, 0]
