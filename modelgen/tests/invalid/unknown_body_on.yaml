# expect: unknown_body_on.yaml:7:22; at `bodies[0].on`; unknown point `elbw`; defined are: O, A
name: x
module_types:
  m: { kind: revolute, axis: z }
chain: [ { module: m, joint: A } ]
bodies:
  - { name: forearm, on: elbw, mass: 1.2 }
