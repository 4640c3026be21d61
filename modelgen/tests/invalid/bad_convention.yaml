# expect: bad_convention.yaml:3:1; expected one of serial, absolute, found `relative`
name: x
convention: relative
module_types:
  m: { kind: revolute, axis: z }
chain: [ { module: m, joint: A } ]
