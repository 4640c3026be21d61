# expect: duplicate_interaction_point.yaml:9:5; at `interaction_points[2]`; duplicate interaction point `B`, already defined at line 7
name: x
module_types:
  m: { kind: revolute, axis: z }
chain: [ { module: m, joint: A, fixed: B } ]
interaction_points:
  - B
  - A
  - B
