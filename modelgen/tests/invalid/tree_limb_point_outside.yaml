# expect: tree_limb_point_outside.yaml:10:28; at `limbs.arm.points[0].on`; unknown point `B`; defined are: S
name: x
module_types:
  m: { kind: revolute, axis: z }
chain:
  - { module: m, joint: A, link: [0.1, 0, 0], fixed: B }
limbs:
  arm:
    chain: [ { module: m, joint: S } ]
    points: [ { name: tip, on: B, offset: [0, 0, 0.1] } ]
branches:
  - { limb: arm, parent: B, suffix: _r }
