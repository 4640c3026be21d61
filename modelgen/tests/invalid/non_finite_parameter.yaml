# expect: non_finite_parameter.yaml:3:15; expected a finite number
name: x
parameters: { l2: .inf }
module_types:
  m: { kind: revolute, axis: z }
chain: [ { module: m, joint: A } ]
