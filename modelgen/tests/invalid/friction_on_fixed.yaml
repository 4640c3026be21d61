# expect: friction_on_fixed.yaml:5:21; no friction on a fixed module
name: x
module_types:
  m: { kind: revolute, axis: z }
  f: { kind: fixed, friction: { viscous: 1 } }
chain: [ { module: m, joint: A }, { module: f, joint: B } ]
