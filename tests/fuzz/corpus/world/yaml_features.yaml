# A world written with YAML's rarer features: anchors and aliases, tags,
# explicit keys, a folded scalar, a document marker. It loads.
%YAML 1.2
---
name: !!str yaml_features
description: >
  Anchors, aliases,
  tags and explicit keys.
terrain: &terrain {min: [-10, -10], max: [10, 10], resolution_m: !!float 0.5}
vegetation:
  - &patch {name: a, polygon: &square [[1, 1], [3, 1], [3, 3], [1, 3]], passable: true}
  - {name: b, polygon: *square}
obstacles:
  - {kind: bale, position: &p [-3, 4]}
  - {kind: rock, position: *p, size: [0.5, 0.5, 0.3]}
? course
: start: [-5, 0]
  goal: [5, 0]
...
