# expect: hybrid_without_mass.yaml; at `hybrid`; expected a layout with mass data
name: x
module_types:
  m: { kind: revolute, axis: z, link: [0.3, 0, 0] }
chain: [ { module: m, joint: A, coordinate: a } ]
hybrid:
  - { name: one, torque_joints: [a] }
