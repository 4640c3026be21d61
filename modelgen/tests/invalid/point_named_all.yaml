# expect: point_named_all.yaml:7:7; at `points[0].name`; a point name other than ALL, index, name; `ALL`
name: x
module_types:
  m: { kind: revolute, axis: z }
chain: [ { module: m, joint: A } ]
points:
  - { name: ALL, on: A, offset: [0, 0, 0.1] }
