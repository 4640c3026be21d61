# expect: tree_branch_unknown_limb.yaml:12:7; at `branches[1].limb`; unknown limb `leg`; defined are: arm
name: x
module_types:
  m: { kind: revolute, axis: z }
chain:
  - { module: m, joint: A, link: [0.1, 0, 0], fixed: B }
limbs:
  arm:
    chain: [ { module: m, joint: S } ]
branches:
  - { limb: arm, parent: B, suffix: _r }
  - { limb: leg, parent: B, suffix: _l }
