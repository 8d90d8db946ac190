# expect: :6:5: vegetation[0].density_per_m2: -5 is out of range: must be (0, 5000]
terrain: {min: [-10, -10], max: [10, 10]}
vegetation:
  - name: grass
    polygon: [[0, 2], [4, 2], [4, 4], [0, 4]]
    density_per_m2: -5
course: {start: [-5, 0], goal: [5, 0]}
