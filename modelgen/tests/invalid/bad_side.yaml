# expect: bad_side.yaml:3:1; at `side`; expected one of left, right, found `up`
name: x
side: up
module_types:
  m: { kind: revolute, axis: z }
chain: [ { module: m, joint: A } ]
