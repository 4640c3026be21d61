# expect: zero_axis.yaml:6:28; at `chain[0].axis`; expected a non-zero axis
name: x
module_types:
  m: { kind: revolute, axis: z }
chain:
  - { module: m, joint: A, axis: [0, 0, 0] }
