# expect: negative_mass.yaml:6:41; at `chain[0].link_body.mass`; expected a positive, finite mass; -1 for size `nominal`
name: x
module_types:
  m: { kind: revolute, axis: z }
chain:
  - { module: m, joint: A, link_body: { mass: -1, com: [0, 0, 0], inertia: [1, 1, 1] } }
