# expect: tree_base_without_parent.yaml:7:28; at `chain[1].base`; `base:` only beside `parent:`; add `parent: <point>`
name: x
module_types:
  m: { kind: revolute, axis: z }
chain:
  - { module: m, joint: A, link: [0.1, 0, 0], fixed: B }
  - { module: m, joint: C, base: [0, 0, 0.1] }
