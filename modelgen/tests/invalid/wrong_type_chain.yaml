# expect: wrong_type_chain.yaml:5:8; at `chain`; expected a list, found integer `3`; hint: write a list of module instances
name: x
module_types:
  m: { kind: revolute, axis: z }
chain: 3
