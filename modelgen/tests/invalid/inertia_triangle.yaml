# expect: inertia_triangle.yaml:6:50; at `chain[0].link_body.inertia`; triangle inequality; a slender rod
name: x
module_types:
  m: { kind: revolute, axis: z }
chain:
  - { module: m, joint: A, link_body: { mass: 1, inertia: [1, 1, 3] } }
