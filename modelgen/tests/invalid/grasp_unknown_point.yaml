# expect: grasp_unknown_point.yaml:12:3; at `grasp.point`; unknown point `C`; defined are: O, A, B
name: x
parameters:
  m_obj: 0.3
module_types:
  m: { kind: revolute, axis: z, link: [0.3, 0, 0] }
chain: [ { module: m, joint: A, fixed: B } ]
grasp:
  mass: m_obj
  stiffness: 1000
  mu: [0.3, 0.6]
  point: C
