# expect: tree_unknown_end_effector.yaml:7:1; at `end_effector`; unknown point `Q`; defined are: O, A, B
name: x
module_types:
  m: { kind: revolute, axis: z }
chain:
  - { module: m, joint: A, link: [0.1, 0, 0], fixed: B }
end_effector: Q
