# expect: :5:5: vegetation[0].polygon: point 2 (12, 4) is outside the terrain [-10, 10] x [-10, 10]
terrain: {min: [-10, -10], max: [10, 10]}
vegetation:
  - name: grass
    polygon: [[0, 2], [4, 2], [12, 4], [0, 4]]
course: {start: [-5, 0], goal: [5, 0]}
