# expect: hybrid_bad_name.yaml; at `hybrid[0].name`; a mask name in lower case
name: x
module_types:
  m: { kind: revolute, axis: z, link: [0.3, 0, 0], link_body: { mass: 1, com: [0.1, 0, 0] } }
chain: [ { module: m, joint: A, coordinate: a }, { module: m, joint: B, coordinate: b } ]
hybrid:
  - { name: Wrist, torque_joints: [a] }
