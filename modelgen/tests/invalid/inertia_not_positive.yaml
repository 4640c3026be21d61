# expect: inertia_not_positive.yaml:6:50; positive definite
name: x
module_types:
  m: { kind: revolute, axis: z }
chain:
  - { module: m, joint: A, link_body: { mass: 1, inertia: [1, 1, 1, 2, 0, 0] } }
