# expect: unknown_size_key.yaml:5:20; at `parameters.l.lrage`; unknown parameter key or size preset `lrage`; did you mean `large`?
name: x
sizes: { small: child, large: adult }
parameters:
  l: { small: 0.2, lrage: 0.3 }
module_types:
  m: { kind: revolute, axis: z }
chain: [ { module: m, joint: A } ]
