# expect: hybrid_duplicate_name.yaml; at `hybrid[1].name`; duplicate hybrid mask `one`
name: x
module_types:
  m: { kind: revolute, axis: z, link: [0.3, 0, 0], link_body: { mass: 1, com: [0.1, 0, 0] } }
chain: [ { module: m, joint: A, coordinate: a }, { module: m, joint: B, coordinate: b } ]
hybrid:
  - { name: one, torque_joints: [a] }
  - { name: one, torque_joints: [b] }
