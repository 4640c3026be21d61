# expect: grasp_negative_mass.yaml:9:3; at `grasp.mass`; expected a positive number, found -0.3
name: x
parameters:
  m_obj: 0.3
module_types:
  m: { kind: revolute, axis: z, link: [0.3, 0, 0] }
chain: [ { module: m, joint: A, fixed: B } ]
grasp:
  mass: -m_obj
  stiffness: 1000
  mu: [0.3, 0.6]
