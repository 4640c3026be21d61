# expect: tree_parent_later.yaml:7:28; at `chain[1].parent`; `E` is defined later, at `chain[2]` (line 8); move this module below `chain[2]`
name: x
module_types:
  m: { kind: revolute, axis: z }
chain:
  - { module: m, joint: A, link: [0.1, 0, 0], fixed: B }
  - { module: m, joint: C, parent: E }
  - { module: m, joint: E, parent: B }
