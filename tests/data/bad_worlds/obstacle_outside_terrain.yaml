# expect: :4:17: obstacles[0].position: footprint corner (10.5, 3.5) is outside the terrain [-10, 10] x [-10, 10]
terrain: {min: [-10, -10], max: [10, 10]}
obstacles:
  - {kind: box, position: [10, 4], size: [1, 1, 1]}
course: {start: [-5, 0], goal: [5, 0]}
