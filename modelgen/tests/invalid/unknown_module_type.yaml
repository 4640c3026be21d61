# expect: unknown_module_type.yaml:6:17; at `chain[0].module`; unknown module type `n`
name: x
module_types:
  m: { kind: revolute, axis: z }
chain:
  - { joint: A, module: n }
