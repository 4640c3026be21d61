# expect: tree_branch_later.yaml:11:18; at `branches[0].parent`; `W_l` is defined later, at `branches[1]` (line 12); move this branch below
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
  - { limb: arm, parent: B, suffix: _l }
