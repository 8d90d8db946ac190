# expect: :4:3: course: missing required key 'goal'
terrain: {min: [-10, -10], max: [10, 10]}
course:
  start: [-5, 0]
  goal_tolerance_m: 2
