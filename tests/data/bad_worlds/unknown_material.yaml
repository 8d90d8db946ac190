# expect: :6:8: terrain.regions[0].material: unknown material 'asphalt'
terrain:
  min: [-10, -10]
  max: [10, 10]
  regions:
    - {material: asphalt, polygon: [[-2, -10], [2, -10], [2, 10], [-2, 10]]}
course: {start: [-5, 0], goal: [5, 0]}
