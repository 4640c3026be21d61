# expect: keyword_gen.yaml:5:23; at `chain[0].joint`; not a keyword of any Rust edition 2015–2024; `gen`
name: x
module_types:
  m: { kind: revolute, axis: z }
chain: [ { module: m, joint: gen } ]
