# expect: upper_case_parameter.yaml:4:3; at `parameters.L1`; a parameter name in lower case; rename it to `l1`
name: x
parameters:
  L1: 0.3
module_types:
  m: { kind: revolute, axis: z, link: [L1, 0, 0] }
chain: [ { module: m, joint: A } ]
