# expect-contains: :5:15: terrain.heightmap.png: asset 'heightmaps/no_such_hill.png' not found (looked for
terrain:
  min: [-10, -10]
  max: [10, 10]
  heightmap: {png: heightmaps/no_such_hill.png, height_scale_m: 2}
course: {start: [-5, 0], goal: [5, 0]}
