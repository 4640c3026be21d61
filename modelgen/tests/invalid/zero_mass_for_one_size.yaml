# expect: zero_mass_for_one_size.yaml:8:41; a positive, finite mass; 0 for size `small`
name: x
sizes: { small: child, large: adult }
parameters: { m: { small: 0, large: 2 } }
module_types:
  m: { kind: revolute, axis: z }
chain:
  - { module: m, joint: A, link_body: { mass: m } }
