# expect: unknown_chain_key.yaml:5:33; at `chain[0].axsi`; unknown key `axsi`; did you mean `axis`?
name: x
module_types:
  m: { kind: revolute, axis: z }
chain: [ { module: m, joint: A, axsi: x } ]
