# expect: coordinate_on_fixed.yaml:8:28; at `chain[1].coordinate`; no coordinate on a fixed module; remove `coordinate:`
name: x
module_types:
  m: { kind: revolute, axis: z }
  f: { kind: fixed }
chain:
  - { module: m, joint: A }
  - { module: f, joint: B, coordinate: t }
