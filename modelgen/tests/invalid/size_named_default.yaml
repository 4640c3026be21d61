# expect: size_named_default.yaml:2:20; at `sizes.default`; a size preset name other than preset, default; `default`
sizes: { small: a, default: b }
name: x
module_types:
  m: { kind: revolute, axis: z }
chain: [ { module: m, joint: A } ]
