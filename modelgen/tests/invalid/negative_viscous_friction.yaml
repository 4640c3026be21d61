# expect: negative_viscous_friction.yaml:7:45; at `module_types.m.friction.viscous`; expected a number at least 0, found -0.03 for size `large`; energy
name: x
sizes: { small: a, large: b }
parameters:
  b: { small: 0.02, large: -0.03 }
module_types:
  m: { kind: revolute, axis: z, friction: { viscous: b } }
chain: [ { module: m, joint: A } ]
