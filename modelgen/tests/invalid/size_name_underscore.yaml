# expect: size_name_underscore.yaml:2:20; at `sizes._1`; a size preset name that starts with a letter; found `_1`
sizes: { small: a, _1: b }
name: x
module_types:
  m: { kind: revolute, axis: z }
chain: [ { module: m, joint: A } ]
