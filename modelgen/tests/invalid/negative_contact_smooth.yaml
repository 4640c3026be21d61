# expect: negative_contact_smooth.yaml:8:31; at `contacts[0].smooth`; expected a positive number, found -0.01
name: x
parameters: { s: -0.01 }
module_types:
  m: { kind: revolute, axis: z }
chain: [ { module: m, joint: A, link: [0.1, 0, 0], fixed: B } ]
contacts:
  - { point: B, viscous: 0.5, smooth: s }
