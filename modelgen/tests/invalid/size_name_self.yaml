# expect: size_name_self.yaml:2:20; at `sizes.self_`; found `self_`; rename it
sizes: { small: a, self_: b }
name: x
module_types:
  m: { kind: revolute, axis: z }
chain: [ { module: m, joint: A } ]
