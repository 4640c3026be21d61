# expect: huge_parameter.yaml:4:3; at `parameters.l`; expected a number of magnitude at most 1e9, found the number 1e300
name: x
parameters:
  l: 1e300
module_types:
  m: { kind: revolute, axis: z }
chain: [ { module: m, joint: A, link: [l, 0, 0] } ]
