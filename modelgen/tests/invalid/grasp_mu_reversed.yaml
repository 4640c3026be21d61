# expect: grasp_mu_reversed.yaml:11:3; at `grasp.mu`; expected the friction coefficient range [min, max] with min ≤ max, found min 0.6 > max 0.3
name: x
parameters:
  m_obj: 0.3
module_types:
  m: { kind: revolute, axis: z, link: [0.3, 0, 0] }
chain: [ { module: m, joint: A, fixed: B } ]
grasp:
  mass: m_obj
  stiffness: 1000
  mu: [0.6, 0.3]
