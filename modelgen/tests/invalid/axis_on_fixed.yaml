# expect: axis_on_fixed.yaml:6:58; no axis on a fixed module
name: x
module_types:
  m: { kind: revolute, axis: z }
  f: { kind: fixed }
chain: [ { module: m, joint: A }, { module: f, joint: B, axis: x } ]
