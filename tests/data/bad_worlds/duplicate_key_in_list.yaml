# expect: :8:5: vegetation[1].passable: key given twice (first at line 6, column 5)
terrain: {min: [-10, -10], max: [10, 10]}
vegetation:
  - {name: grass, polygon: [[0, 3], [4, 3], [4, 7]]}
  - name: brush
    passable: false
    polygon: [[-4, 3], [-1, 3], [-1, 7]]
    passable: true
course: {start: [-5, 0], goal: [5, 0]}
