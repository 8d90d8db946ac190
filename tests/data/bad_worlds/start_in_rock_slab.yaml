# expect: :11:3: course.start: (-5, 0) is inside or too close to a region of obstacle material 'slab': 0.00 m from it, needs at least 0.45 m (vehicle half-width 0.35 m + 0.1 m)
materials:
  - {name: slab, texture: rock, color: [0.4, 0.4, 0.4], class: obstacle}
terrain:
  min: [-10, -10]
  max: [10, 10]
  regions:
    - {material: slab, polygon: [[-7, -2], [-3, -2], [-3, 2], [-7, 2]]}
course:
  goal: [5, 0]
  start: [-5, 0]
