# expect: duplicate_point.yaml:7:18; duplicate point `A`; already defined at line 6
name: x
module_types:
  m: { kind: revolute, axis: z }
chain:
  - { module: m, joint: A }
  - { module: m, joint: A }
