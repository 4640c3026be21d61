# expect: unknown_contact_point.yaml:7:7; at `contacts[0].point`; unknown point `Q`
name: x
module_types:
  m: { kind: revolute, axis: z }
chain: [ { module: m, joint: A } ]
contacts:
  - { point: Q, viscous: 1 }
