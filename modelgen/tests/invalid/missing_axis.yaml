# expect: missing_axis.yaml:5:12; an `axis:` for this joint
name: x
module_types:
  m: { kind: revolute }
chain: [ { module: m, joint: A } ]
