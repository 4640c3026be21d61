# expect: duplicate_module_type.yaml:5:3; at `module_types.m`; duplicate module type `m`, already defined at line 4
name: x
module_types:
  m: { kind: revolute, axis: z }
  m: { kind: prismatic, axis: x }
chain: [ { module: m, joint: A } ]
