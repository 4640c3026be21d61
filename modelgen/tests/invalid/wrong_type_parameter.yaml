# expect: wrong_type_parameter.yaml:4:3; at `parameters.l1`; expected a number, or a mapping of size presets to numbers, found a list of 2 items
name: x
parameters:
  l1: [0.3, 0.4]
module_types:
  m: { kind: revolute, axis: z }
chain: [ { module: m, joint: A } ]
