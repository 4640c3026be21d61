# expect: inertia_components.yaml:6:50; expected 3 principal moments; found 4 components
name: x
module_types:
  m: { kind: revolute, axis: z }
chain:
  - { module: m, joint: A, link_body: { mass: 1, inertia: [1, 1, 1, 0] } }
