# expect: :6:3: terrain.resolutoin_m: unknown key (expected one of: min, max, resolution_m, base_material, noise, heightmap, ramps, regions)
name: unknown_key
terrain:
  min: [-10, -10]
  max: [10, 10]
  resolutoin_m: 0.2
course: {start: [-5, 0], goal: [5, 0]}
