# expect: unknown_point_on.yaml:7:16; unknown point `Z`; defined are: O, A
name: x
module_types:
  m: { kind: revolute, axis: z }
chain: [ { module: m, joint: A } ]
points:
  - { name: P, on: Z, offset: [0, 0, 0] }
