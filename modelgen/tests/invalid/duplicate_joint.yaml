# expect: duplicate_joint.yaml:7:18; at `chain[1].joint`; duplicate point `B`, already defined at line 6; give each point its own name
name: x
module_types:
  m: { kind: revolute, axis: z }
chain:
  - { module: m, joint: A, fixed: B }
  - { module: m, joint: B }
