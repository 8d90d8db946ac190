# expect: :6:5: vegetation[0].polygon: the polygon is self-intersecting: edge 0 (point 0 to 1) meets edge 2 (point 2 to 3)
terrain: {min: [-10, -10], max: [10, 10]}
vegetation:
  - name: bowtie_brush
    passable: false
    polygon: [[0, 3], [4, 7], [4, 3], [0, 7]]
course: {start: [-5, 0], goal: [5, 0]}
