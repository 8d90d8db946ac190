# What probing buys where it should pay: `tall-grass`, whose straight line
# crosses passable tall grass that stereo calls an obstacle, beside brush that
# is not passable. The full system against the same without probing (every
# sensed obstacle lethal), seeds 1..8, three runs: 16 cells. The summary's
# attribution table gives, at every run, what probing costs or buys; with
# `attribution.yaml`'s `barrier` and `lane` cells (whose obstacles are all
# solid) it decides whether probing earns its place in the default.
#
#   lagr sweep experiments/probing.yaml --out out/probing
name: probing
worlds: [tall-grass]
modes: [learn, learn-no-probing]
seeds: {from: 1, to: 8}
runs: 3
timeout_s: 3600
