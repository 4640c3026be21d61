# expect: tree_branch_cycle.yaml:11:18; at `branches[0].parent`; cycle: branches[0] → branches[1] → branches[0]; a layout is a tree
name: x
module_types:
  m: { kind: revolute, axis: z }
chain:
  - { module: m, joint: A, link: [0.1, 0, 0], fixed: B }
limbs:
  arm:
    chain: [ { module: m, joint: S, link: [0.1, 0, 0], fixed: W } ]
branches:
  - { limb: arm, parent: W_l, suffix: _r }
  - { limb: arm, parent: W_r, suffix: _l }
