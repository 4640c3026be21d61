# expect: tree_unknown_parent.yaml:7:28; at `chain[1].parent`; unknown parent point `Z`; defined are: O, A, B
name: x
module_types:
  m: { kind: revolute, axis: z }
chain:
  - { module: m, joint: A, link: [0.1, 0, 0], fixed: B }
  - { module: m, joint: C, parent: Z }
