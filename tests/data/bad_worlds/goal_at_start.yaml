# expect: :5:3: course.goal: (-4, 0) is within goal_tolerance_m (1.5) of the start (-5, 0)
terrain: {min: [-10, -10], max: [10, 10]}
course:
  start: [-5, 0]
  goal: [-4, 0]
