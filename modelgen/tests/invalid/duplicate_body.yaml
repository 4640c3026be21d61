# expect: duplicate_body.yaml:8:7; duplicate body `arm`
name: x
module_types:
  m: { kind: revolute, axis: z }
chain: [ { module: m, joint: A } ]
bodies:
  - { name: arm, on: A, mass: 1 }
  - { name: arm, on: A, mass: 2 }
