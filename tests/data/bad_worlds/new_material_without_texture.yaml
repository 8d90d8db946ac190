# expect: :3:5: materials[0]: new material 'gravel' needs a 'texture'
materials:
  - name: gravel
    color: [0.5, 0.5, 0.5]
    class: ground
terrain: {min: [-10, -10], max: [10, 10]}
course: {start: [-5, 0], goal: [5, 0]}
