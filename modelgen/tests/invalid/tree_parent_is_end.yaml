# expect: tree_parent_is_end.yaml:7:28; at `chain[1].parent`; `T` is defined later, at `end` (line 8); hang the module from a joint or fixed point
name: x
module_types:
  m: { kind: revolute, axis: z }
chain:
  - { module: m, joint: A, link: [0.1, 0, 0] }
  - { module: m, joint: C, parent: T }
end: T
