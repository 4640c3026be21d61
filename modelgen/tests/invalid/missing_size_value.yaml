# expect: missing_size_value.yaml:4:15; a value for size `large`
name: x
sizes: { small: a, large: b }
parameters: { l2: { small: 0.1 } }
module_types:
  m: { kind: revolute, axis: z }
chain: [ { module: m, joint: A } ]
