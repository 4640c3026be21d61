# expect: contact_at_origin_without_smoothing.yaml:7:29; at `contacts[0].smooth`; expected a positive number, found 0; the contact force divides
name: x
module_types:
  m: { kind: revolute, axis: z }
chain: [ { module: m, joint: A, link_body: { mass: 1 } } ]
contacts:
  - { point: O, coulomb: 1, smooth: 0 }
