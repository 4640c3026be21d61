# expect: unknown_interaction_point.yaml:7:22; at `interaction_points[0]`; unknown point `handel`; did you mean `handle`?
name: x
module_types:
  m: { kind: revolute, axis: z }
chain: [ { module: m, joint: A, link: [1, 0, 0] } ]
end: handle
interaction_points: [handel]
