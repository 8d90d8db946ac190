# expect: :5:30: terrain.regions[0].polygon: needs at least 3 points, got 2
terrain:
  min: [-10, -10]
  max: [10, 10]
  regions: [{material: road, polygon: [[0, 0], [1, 1]]}]
course: {start: [-5, 0], goal: [5, 0]}
