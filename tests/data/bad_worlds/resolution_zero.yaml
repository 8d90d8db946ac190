# expect: :5:3: terrain.resolution_m: 0 is out of range: must be (0, 5]
terrain:
  min: [-10, -10]
  max: [10, 10]
  resolution_m: 0
course: {start: [-5, 0], goal: [5, 0]}
