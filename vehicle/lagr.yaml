# The simulated LAGR robot: body, drive, sensors and camera rig.
# Every key, its unit and default: docs/vehicle.md. Frames: vehicle frame V is
# x forward, y left, z up, origin on the ground at the footprint centre.
# Each top-level section is decoded by its own module:
#   body, drive       -> vehicle/vehicle_config.h
#   sensors           -> vehicle/sensor_config.h
#   pose_filter       -> vehicle/pose_filter.h
#   cameras           -> vehicle/camera_rig_config.h
#   perception        -> perception/perception_options.h

body:
  mass_kg: 120.0
  length_m: 1.2          # footprint, bumper to rear
  width_m: 0.7
  height_m: 0.6          # chassis box height
  ground_clearance_m: 0.15
  bumper_height_m: 0.25  # top of the front contact bumper above ground

drive:
  wheel_radius_m: 0.2
  track_width_m: 0.6     # between left and right wheel centres
  wheelbase_m: 0.8       # between front and rear axles
  max_speed_mps: 1.3
  max_torque_nm: 40.0    # per side, at the wheels
  motor_torque_constant_nm_per_a: 2.0
  motor_speed_gain: 60.0 # N*m per (m/s) of wheel speed error, before the torque limit

sensors: {}

pose_filter: {}

cameras: {}

perception:
  max_step_m: 0.15       # d in §3.1: the largest step the vehicle can negotiate
