# expect: deep_expression.yaml:6:40; at `chain[0].link[0]`; more than 32 nested parentheses or signs
name: x
parameters: { l: 0.1 }
module_types:
  m: { kind: revolute, axis: z }
chain: [ { module: m, joint: A, link: ["((((((((((((((((((((((((((((((((((((((((l))))))))))))))))))))))))))))))))))))))))", 0, 0] } ]
