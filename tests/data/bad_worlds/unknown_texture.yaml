# expect: :4:5: materials[0].texture: 'marble' is not one of: dirt, road, mown_grass, field_grass, leaf_litter, tall_grass, brush, bark, canopy, fence, rock, wall, bale
materials:
  - name: gravel
    texture: marble
    color: [0.5, 0.5, 0.5]
    class: ground
terrain: {min: [-10, -10], max: [10, 10]}
course: {start: [-5, 0], goal: [5, 0]}
