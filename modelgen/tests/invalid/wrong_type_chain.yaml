# expect: wrong_type_chain.yaml:5:8; at `chain`; invalid type
name: x
module_types:
  m: { kind: revolute, axis: z }
chain: 3
