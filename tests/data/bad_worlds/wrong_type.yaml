# expect: :5:3: terrain.resolution_m: expected a number, got 'fine'
terrain:
  min: [-10, -10]
  max: [10, 10]
  resolution_m: fine
course: {start: [-5, 0], goal: [5, 0]}
