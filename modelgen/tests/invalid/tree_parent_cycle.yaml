# expect: tree_parent_cycle.yaml:7:28; at `chain[1].parent`; cycle: chain[1] → chain[2] → chain[1]; a layout is a tree
name: x
module_types:
  m: { kind: revolute, axis: z }
chain:
  - { module: m, joint: A, link: [0.1, 0, 0], fixed: B }
  - { module: m, joint: C, parent: F }
  - { module: m, joint: E, fixed: F }
