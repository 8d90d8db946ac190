# Learning under a change of light: `barrier` and `lane` with cast shadows and
# auto exposure, run 1 under the morning sun (09:00 solar time) and runs 2-3
# under the afternoon sun (15:00), so the shadows lie on the other side of
# everything that stands and the models learned in run 1 meet other images of
# the same place. The full system (learn) against the baseline (geometry) over
# seeds 1..8: 32 cells. No copy of a world or vehicle file: the light, the
# shadows and the exposure are course options (`lagr course --lighting
# 09:00,15:00 --shadows on --exposure auto`). Its expectations are the
# learning goals: on barrier and lane learn's run 3 at least twice as fast as
# geometry's, and on barrier learn's run 3 at most half of its run 1 (IQMs
# over the seeds).
#
#   lagr sweep experiments/lighting_change.yaml --out out/lighting_change
name: lighting_change
worlds: [barrier, lane]
modes: [learn, geometry]
seeds: {from: 1, to: 8}
runs: 3
timeout_s: 5400
course_options:
  shadows: true
  exposure: auto
  lighting: "09:00,15:00"
expect:
  - {world: barrier, mode: learn, metric: time_ratio, baseline: geometry, run: 3, at_most: 0.5}
  - {world: lane, mode: learn, metric: time_ratio, baseline: geometry, run: 3, at_most: 0.5}
  - {world: barrier, mode: learn, metric: run3_over_run1, at_most: 0.5}
