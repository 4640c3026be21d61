# expect: missing_joint.yaml:6:5; at `chain[0]`; missing required key `joint`; add the required key `joint`
name: x
module_types:
  m: { kind: revolute, axis: z }
chain:
  - { module: m, axis: x }
