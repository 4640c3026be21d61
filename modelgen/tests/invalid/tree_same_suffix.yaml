# expect: tree_same_suffix.yaml:12:41; at `branches[1].suffix`; duplicate branch suffix (of one limb) `_r`, already defined at line 11
name: x
module_types:
  m: { kind: revolute, axis: z }
chain:
  - { module: m, joint: A, link: [0.1, 0, 0], fixed: B }
limbs:
  arm:
    chain: [ { module: m, joint: S, coordinate: s } ]
branches:
  - { limb: arm, parent: B, suffix: _r }
  - { limb: arm, parent: B, side: left, suffix: _r }
