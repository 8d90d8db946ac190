# expect: :4:6: materials[1].name: material 'gravel' is declared twice
materials:
  - {name: gravel, texture: road, color: [0.5, 0.5, 0.5], class: ground}
  - {name: gravel, texture: road, color: [0.6, 0.6, 0.6], class: ground}
terrain: {min: [-10, -10], max: [10, 10]}
course: {start: [-5, 0], goal: [5, 0]}
