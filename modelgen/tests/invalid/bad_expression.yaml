# expect: bad_expression.yaml:6:40; `l2 +`; expected a number or an expression
name: x
parameters: { l2: 0.1 }
module_types:
  m: { kind: revolute, axis: z }
chain: [ { module: m, joint: A, link: ["l2 +", 0, 0] } ]
