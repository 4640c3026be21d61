# expect: grasp_ground_point.yaml:12:3; at `grasp.point`; expected a point that moves with the arm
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
  point: O
