# expect: unknown_kind.yaml:4:14; at `module_types.m.kind`; unknown value `rotary`, expected one of `revolute`, `prismatic`, `fixed`
name: x
module_types:
  m: { kind: rotary, axis: z }
chain: [ { module: m, joint: A } ]
