# Models carried from one course to another, as small as it gets: learn on
# quick, and on flat run 1 starts from quick's models (learn-carried) or cold
# (learn). One run a cell: three cells (no carried cell on quick itself).
name: carried_quick_flat
worlds: [quick, flat]
seeds: [1]
runs: 1
modes:
  - learn
  - {name: learn-carried, preset: learn, models_from: {world: quick, mode: learn}}
