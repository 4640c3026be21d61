# expect: tree_branch_self.yaml:11:18; at `branches[0].parent`; `W_r` is a point of this branch itself; name as `parent` a point
name: x
module_types:
  m: { kind: revolute, axis: z }
chain:
  - { module: m, joint: A, link: [0.1, 0, 0], fixed: B }
limbs:
  arm:
    chain: [ { module: m, joint: S, link: [0.1, 0, 0], fixed: W } ]
branches:
  - { limb: arm, parent: W_r, suffix: _r }
