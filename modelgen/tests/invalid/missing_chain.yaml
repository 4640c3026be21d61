# expect: missing_chain.yaml:2:1; missing required key `chain`; add the required key `chain`
name: x
module_types:
  m: { kind: revolute, axis: z }
