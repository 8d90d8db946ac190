# expect: :4:24: terrain.regions[0].polygon: points 2 and 3 are the same point (4, 7): a polygon's points must differ from the next
terrain:
  regions:
    - {material: road, polygon: [[0, 3], [4, 3], [4, 7], [4, 7], [0, 7]]}
course: {start: [-5, 0], goal: [5, 0]}
