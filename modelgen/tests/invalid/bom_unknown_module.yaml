# expect: bom_unknown_module.yaml:5:12; at `chain[0].module`; unknown module type `n`
name: x
module_types:
  m: { kind: revolute, axis: z }
chain: [ { module: n, joint: A } ]
