# flat: a small flat dirt world for tests. 40 m x 40 m, no relief, no
# vegetation, no obstacles; start and goal 20 m apart along east.
name: flat
description: Flat dirt, 40 m x 40 m, nothing on it; start and goal 20 m apart.
terrain:
  min: [-20, -20]
  max: [20, 20]
  resolution_m: 0.2
  base_material: dirt
course:
  start: [-10, 0]
  start_yaw_deg: 0
  goal: [10, 0]
  goal_tolerance_m: 1.0
  time_limit_s: 120
  seed: 1
