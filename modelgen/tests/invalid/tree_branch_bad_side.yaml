# expect: tree_branch_bad_side.yaml:11:29; at `branches[0].side`; expected one of left, right, found `middle`; write `side: left`
name: x
module_types:
  m: { kind: revolute, axis: z }
chain:
  - { module: m, joint: A, link: [0.1, 0, 0], fixed: B }
limbs:
  arm:
    chain: [ { module: m, joint: S } ]
branches:
  - { limb: arm, parent: B, side: middle, suffix: _r }
