# measured_depth_2.yaml's 2 m of depth, going on only from obstacles the
# vehicle has felt (cost_map.measured_depth_felt_only; docs/planner.md): the
# hidden depth of a wall is priced once a push into it has failed, and a stand
# of grass nothing has been learned of is probed as shipped. Otherwise
# planner/planner.yaml as it ships.
planner:
  world_model:
    resolution_m: 0.2
    margin_m: 20.0
    stereo_weight: 1.0
    learned_near_weight: 0.5
    learned_far_weight: 0.15
    estimate_weight_scale: 1.0
    learned_far_max_probability: 0.6
    infrared_weight: 1.0
    infrared_clears_relief: true
    driven_weight: 4.0
    bumper_weight: 40.0
    stall_weight: 40.0
    max_weight: 50.0
    hit_floor_probability: 0.9
    hit_clear_probability: 0.3
    full_confidence_weight: 4.0
    stereo_max_range_m: 8.0
  cost_map:
    unknown_cost: 0.1
    cost_per_probability: 6.0
    free_probability: 0.0
    lethal_probability: 0.65
    lethal_inflation_m: 0.35
    cost_inflation_m: 0.7
    inflation_cost: 3.0
    probe_cost: 6.0
    probe_crossing_cost_m: 0.0
    probe_measured: false
    measured_probe_factor: 10.0
    measured_depth_m: 2.0
    measured_depth_felt_only: true
    probe_relief: true
  ompl:
    planner: bitstar
    budget_iterations: 5000
    heuristic: coarse_grid
    coarse_resolution_m: 1.0
    samples_per_batch: 100
    corridor_fraction: 0.7
    corridor_slack: 0.1
    rewire_factor: 1.1
    refine: true
    refine_rounds: 6
    refine_max_segment_m: 1.0
    seed: 1
  replanner:
    cycle_period_s: 0.2
    replan_period_s: 2.0
    cost_increase_fraction: 0.05
    retry_period_s: 0.5
  follower:
    lookahead_m: 1.2
    turn_in_place_rad: 0.9
    turn_in_place_rate_radps: 1.2
    max_yaw_rate_radps: 1.5
    goal_slow_distance_m: 2.0
    min_speed_mps: 0.2
    slow_cost: 3.0
    slow_window_m: 2.0
    turn_clearance_m: 0.0
  reflexes:
    backup_distance_m: 1.0
    backup_speed_mps: 0.4
    backup_timeout_s: 6.0
    hit_beyond_bumper_m: 0.1
    hit_half_width_m: 0.3
    ir_slow_m: 1.0
    ir_stop_m: 0.35
    stuck_time_s: 4.0
    stuck_progress_m: 0.25
    stuck_turn_rad: 0.2
    stall_current_a: 18.0
    stall_speed_mps: 0.1
    stall_time_s: 0.5
  navigator:
    goal_tolerance_m: 1.0
    arrival_margin_m: 0.75
    arrival_sigmas: 3.0
    time_limit_s: 600.0
    driven_mark_every_m: 0.2
    tip_angle_deg: 60.0
    tip_time_s: 2.0
