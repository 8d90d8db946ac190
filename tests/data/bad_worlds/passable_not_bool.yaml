# expect: :5:5: vegetation[0].passable: expected true or false, got 'sometimes'
terrain: {min: [-10, -10], max: [10, 10]}
vegetation:
  - polygon: [[0, 2], [4, 2], [4, 4], [0, 4]]
    passable: sometimes
course: {start: [-5, 0], goal: [5, 0]}
