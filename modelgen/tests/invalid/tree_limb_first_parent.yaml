# expect: tree_limb_first_parent.yaml:9:37; at `limbs.arm.chain[0].parent`; no `parent:` on a limb's first module; set it (and `base:`) on each entry of `branches:`
name: x
module_types:
  m: { kind: revolute, axis: z }
chain:
  - { module: m, joint: A, link: [0.1, 0, 0], fixed: B }
limbs:
  arm:
    chain: [ { module: m, joint: S, parent: B } ]
branches:
  - { limb: arm, parent: B, suffix: _r }
