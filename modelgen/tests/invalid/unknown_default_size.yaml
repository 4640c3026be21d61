# expect: unknown_default_size.yaml:3:1; unknown size preset `huge`
name: x
default_size: huge
module_types:
  m: { kind: revolute, axis: z }
chain: [ { module: m, joint: A } ]
