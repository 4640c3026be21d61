# expect: zero_friction_smooth.yaml:4:73; at `module_types.m.friction.smooth`; expected a positive number, found 0; the smooth law divides
name: x
module_types:
  m: { kind: revolute, axis: z, friction: { viscous: 0.1, coulomb: 0.2, smooth: 0 } }
chain: [ { module: m, joint: A } ]
