# expect: :4:3: terrain.max: (10, -20) must exceed min (-10, -10) in both axes
terrain:
  min: [-10, -10]
  max: [10, -20]
course: {start: [-5, 0], goal: [5, 0]}
