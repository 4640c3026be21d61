# expect: undefined_parameter.yaml:7:35; at `chain[0].link[0]`; unknown parameter `l22`; did you mean `l2`?
name: x
parameters: { l2: 0.1 }
module_types:
  m: { kind: revolute, axis: z }
chain:
  - { module: m, joint: A, link: [l22, 0, 0] }
