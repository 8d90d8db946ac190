# The planner file of the memory file seed (tests/fuzz/make_seeds.sh): a coarse
# world model, so the memory file holds few cells.
planner:
  world_model: {resolution_m: 0.5}
