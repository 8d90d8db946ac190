faults:
  - {kind: gps_outage, at_s: 5, duration_s: 30}
  - {kind: gps_jump, rate_per_min: 0.5, duration_s: 10, offset_east_m: 3, offset_north_m: -2, run: 2}
  - {kind: gyro_bias, at_s: 1, duration_s: 5, gyro_bias_radps: 0.02}
  - {kind: encoder_dropout, at_s: 2, duration_s: 1}
  - {kind: camera_drop, probability: 0.1}
  - {kind: camera_late, probability: 0.05, delay_s: 0.3}
  - {kind: pair_lost, at_s: 10, duration_s: 20, pair: 1}
  - {kind: bumper_stuck, at_s: 12, duration_s: 4}
