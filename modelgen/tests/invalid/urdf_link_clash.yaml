# expect: urdf_link_clash.yaml:7:7; at `points[0].name`; `body_A` gives the URDF link `body_A`, which `A` at `chain[0].joint` (line 5) also gives
name: x
module_types:
  m: { kind: revolute, axis: z }
chain: [ { module: m, joint: A } ]
points:
  - { name: body_A, on: A, offset: [0, 0, 0.1] }
