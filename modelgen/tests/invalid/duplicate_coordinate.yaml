# expect: duplicate_coordinate.yaml:7:28; duplicate coordinate `t`
name: x
module_types:
  m: { kind: revolute, axis: z }
chain:
  - { module: m, joint: A, coordinate: t }
  - { module: m, joint: B, coordinate: t }
