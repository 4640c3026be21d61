# expect: tree_unused_limb.yaml:8:3; at `limbs.arm`; the limb `arm` is not used by any branch; or remove the limb
name: x
module_types:
  m: { kind: revolute, axis: z }
chain:
  - { module: m, joint: A, link: [0.1, 0, 0], fixed: B }
limbs:
  arm:
    chain: [ { module: m, joint: S } ]
