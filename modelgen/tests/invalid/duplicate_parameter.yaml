# expect: duplicate_parameter.yaml:6:3; at `parameters.l1`; duplicate parameter `l1`, already defined at line 4; give each parameter its own name
name: x
parameters:
  l1: 0.3
  l2: 0.25
  l1: 0.2
module_types:
  m: { kind: revolute, axis: z }
chain: [ { module: m, joint: A, link: [l1, 0, 0] } ]
