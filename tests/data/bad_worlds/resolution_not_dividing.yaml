# expect: :5:3: terrain.resolution_m: 0.3 does not divide the extent 20 m x 20 m into whole cells
terrain:
  min: [-10, -10]
  max: [10, 10]
  resolution_m: 0.3
course: {start: [-5, 0], goal: [5, 0]}
