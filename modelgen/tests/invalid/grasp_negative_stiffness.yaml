# expect: grasp_negative_stiffness.yaml:10:3; at `grasp.stiffness`; expected a positive number, found -5
name: x
parameters:
  m_obj: 0.3
module_types:
  m: { kind: revolute, axis: z, link: [0.3, 0, 0] }
chain: [ { module: m, joint: A, fixed: B } ]
grasp:
  mass: m_obj
  stiffness: -5
  mu: [0.3, 0.6]
