# expect: negative_skin_coulomb.yaml:7:17; at `contacts[0].coulomb`; expected a number at least 0, found -0.3
name: x
module_types:
  m: { kind: revolute, axis: z }
chain: [ { module: m, joint: A } ]
contacts:
  - { point: A, coulomb: -0.3 }
