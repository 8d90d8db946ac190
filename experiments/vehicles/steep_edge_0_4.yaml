# vehicle/lagr.yaml with perception.steep_edge_baseline_m 0.4 (docs/learner.md,
# "Banks' edges"): a cell is also steep when the cell 0.4 m away lies lower by
# more than the steepest climb over that distance, so the top of a bank
# falling away is an obstacle before the vehicle stands on it. Otherwise the
# vehicle as it ships.

body:
  mass_kg: 120.0
  length_m: 1.2          # footprint, bumper face to rear
  width_m: 0.7
  height_m: 0.6          # top of the chassis box above ground
  ground_clearance_m: 0.15
  bumper_height_m: 0.25  # top of the front contact bumper above ground
  bumper_depth_m: 0.05   # the bumper plate stands this far out of the chassis front
  cg_height_m: 0.35      # centre of mass above ground

drive:
  wheel_radius_m: 0.2
  track_width_m: 0.6     # between left and right wheel centres
  wheelbase_m: 0.45      # between front and rear axles (shorter than the track, so it pivots)
  wheels_per_side: 2     # ray-cast contact points per side
  max_speed_mps: 1.3
  max_torque_nm: 60.0    # per side, at the wheels
  motor_torque_constant_nm_per_a: 2.0
  no_load_current_a: 0.5
  motor_speed_gain: 150.0  # N*m per (m/s) of wheel speed error, before the torque limit
  drivetrain_inertia_kgm2: 0.4   # per side, reflected to the wheel axle
  suspension_stiffness_npm: 12000.0  # per wheel
  suspension_damping_nspm: 800.0     # per wheel
  suspension_travel_m: 0.08
  slip_velocity_mps: 0.05  # tyre friction saturates at this slip speed
  lateral_friction_scale: 0.45  # lugged tyres scrub sideways more easily

sensors:                 # each sampled on the simulation clock at rate_hz
  gps:
    rate_hz: 5.0
    white_sigma_m: 0.3     # per axis, independent each fix
    bias_sigma_m: 0.25     # per axis, wandering bias (first-order Gauss-Markov)
    bias_tau_s: 100.0
    dropout_rate_per_s: 0.0  # 0: no dropouts
    dropout_mean_s: 2.0
  imu:
    rate_hz: 120.0
    accel_sigma_mps2: 0.05
    accel_bias_sigma_mps2: 0.02
    gyro_sigma_radps: 0.005
    gyro_bias_sigma_radps: 0.0005
    tilt_correction_tau_s: 2.0
  encoders:
    rate_hz: 60.0
    ticks_per_rev: 1024
  ir:
    rate_hz: 20.0
    max_range_m: 1.0
    sigma_m: 0.02
    mount_height_m: 0.3
    lateral_offset_m: 0.2
    outward_angle_deg: 10.0
  bumper:
    rate_hz: 60.0
  motors:
    rate_hz: 60.0
    current_sigma_a: 0.1
    slip_min_speed_mps: 0.05

pose_filter:             # EKF over (east, north, yaw, speed, yaw rate)
  accel_sigma_mps2: 0.5
  yaw_accel_sigma_radps2: 1.0
  position_sigma_mps: 0.05
  yaw_sigma_radps: 0.01
  encoder_speed_sigma_mps: 0.05
  gyro_rate_sigma_radps: 0.01
  gps_sigma_floor_m: 0.1
  initial_position_sigma_m: 0.5
  initial_yaw_sigma_deg: 2.0

cameras:
  # Two rectified stereo pairs on the mast (docs/cameras.md). The LEFT pair is
  # yawed to the RIGHT and the RIGHT pair to the LEFT; views overlap ahead.
  width_px: 320
  height_px: 240
  rate_hz: 5.0           # of simulation time
  hfov_deg: 65.0
  baseline_m: 0.12
  noise_sigma: 2.0       # Gaussian pixel noise, 8-bit grey levels
  exposure_gain: 1.0
  exposure: fixed        # or auto: each pair adapts its gain (docs/cameras.md, "Exposure")
  pairs:
    - name: left         # looks right of the heading
      position_m: [0.3, 0.1, 1.05]   # its left camera, vehicle frame, z above ground
      yaw_deg: -20.0
      pitch_deg: 22.0    # down: ground from about 1 m to the horizon in view
      roll_deg: 0.0
    - name: right        # looks left of the heading
      position_m: [0.3, -0.1, 1.05]
      yaw_deg: 20.0
      pitch_deg: 22.0
      roll_deg: 0.0

perception:              # the learner of Shneier et al.; every key: docs/learner.md
  stereo: sgbm           # sgbm (real stereo) or ideal (range from rendered depth): docs/cameras.md
  max_step_m: 0.15       # d in §3.1: the largest step the vehicle can negotiate
  max_ground_slope: 0.5  # rise over run; steeper counts as "abrupt"
  steep_edge_baseline_m: 0.4  # also steep: the edge of a bank falling away (docs/learner.md)
  grid_cells: 201        # 201 x 201 cells of 0.2 m: 40 m, north/east aligned
  cell_size_m: 0.2
  min_cell_points: 510   # sample size for a model candidate (§3.1 step 3)
  min_label_fraction: 0.95
  merge_threshold: 0.10  # Dist(c, m) under which a cell merges into a model
  model_limit: 40
  model_freeze_points: 10000
  sweep_period_s: 2.0    # all-pairs model sweep (§3.1 step 6)
  weights: {rg: 1.0, gb: 1.0, intensity: 1.0, lbp: 1.0, contrast: 1.0}
  window_px: 16          # §3.2 classification window
  accept_threshold: 0.35 # Dist under which a window's best match is accepted (docs/evaluation.md)

calibration:             # what the onboard software believes minus the truth; 0: it knows the robot exactly
  ir_lateral_offset_m: 0.0
  ir_outward_angle_deg: 0.0
