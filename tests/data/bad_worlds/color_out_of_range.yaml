# expect: :4:5: materials[0].color: element 1 (1.5) is out of range: must be [0, 1]
materials:
  - name: dirt
    color: [0.5, 1.5, 0.2]
terrain: {min: [-10, -10], max: [10, 10]}
course: {start: [-5, 0], goal: [5, 0]}
