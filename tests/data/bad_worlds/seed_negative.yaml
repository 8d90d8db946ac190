# expect: :5:3: course.seed: -3 is out of range: must be [0, 2000000000]
terrain: {min: [-10, -10], max: [10, 10]}
course:
  start: [-5, 0]
  seed: -3
  goal: [5, 0]
