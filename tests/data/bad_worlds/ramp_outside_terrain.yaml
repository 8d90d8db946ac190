# expect: :6:8: terrain.ramps[0].start: (-12, 0) is outside the terrain [-10, 10] x [-10, 10]
terrain:
  min: [-10, -10]
  max: [10, 10]
  ramps:
    - {start: [-12, 0], slope_deg: 10}
course: {start: [-5, 0], goal: [5, 0]}
