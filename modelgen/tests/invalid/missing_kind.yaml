# expect: missing_kind.yaml:4:6; at `module_types.m`; missing required key `kind`
name: x
module_types:
  m: { axis: z }
chain: [ { module: m, joint: A } ]
