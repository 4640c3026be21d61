# expect: bad_axis_name.yaml:6:28; expected an axis, found `w`
name: x
module_types:
  m: { kind: revolute, axis: z }
chain:
  - { module: m, joint: A, axis: w }
