# expect: :4:6: obstacles[0].kind: 'pyramid' is not one of: box, fence, wall, bale, tree, rock
terrain: {min: [-10, -10], max: [10, 10]}
obstacles:
  - {kind: pyramid, position: [0, 4], size: [1, 1, 1]}
course: {start: [-5, 0], goal: [5, 0]}
