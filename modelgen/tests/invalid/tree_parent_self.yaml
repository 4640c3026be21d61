# expect: tree_parent_self.yaml:7:38; at `chain[1].parent`; `D` is a point of this module itself; name as `parent` a point
name: x
module_types:
  m: { kind: revolute, axis: z }
chain:
  - { module: m, joint: A, link: [0.1, 0, 0], fixed: B }
  - { module: m, joint: C, fixed: D, parent: D }
