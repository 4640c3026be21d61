# expect: grasp_bad_axis.yaml:12:3; at `grasp.axis`; expected a non-zero axis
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
  axis: [0, 0, 0]
