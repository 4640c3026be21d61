# expect: empty_chain.yaml:5:1; at `chain`; the chain has no actuated joint
name: x
module_types:
  m: { kind: revolute, axis: z }
chain: []
