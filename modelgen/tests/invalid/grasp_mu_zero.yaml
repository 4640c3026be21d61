# expect: grasp_mu_zero.yaml:11:8; at `grasp.mu[0]`; expected a positive number, found 0
name: x
parameters:
  m_obj: 0.3
module_types:
  m: { kind: revolute, axis: z, link: [0.3, 0, 0] }
chain: [ { module: m, joint: A, fixed: B } ]
grasp:
  mass: m_obj
  stiffness: 1000
  mu: [0, 0.3]
