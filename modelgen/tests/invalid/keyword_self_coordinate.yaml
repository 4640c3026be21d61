# expect: keyword_self_coordinate.yaml:6:28; at `chain[0].coordinate`; not a keyword of any Rust edition; `Self`
name: x
module_types:
  m: { kind: revolute, axis: z }
chain:
  - { module: m, joint: A, coordinate: Self }
