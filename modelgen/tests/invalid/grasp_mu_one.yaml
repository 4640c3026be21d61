# expect: grasp_mu_one.yaml:11:3; at `grasp.mu`; expected the friction coefficient range [min, max] (2 numbers), found 1 value
name: x
parameters:
  m_obj: 0.3
module_types:
  m: { kind: revolute, axis: z, link: [0.3, 0, 0] }
chain: [ { module: m, joint: A, fixed: B } ]
grasp:
  mass: m_obj
  stiffness: 1000
  mu: [0.3]
