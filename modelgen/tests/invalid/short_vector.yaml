# expect: short_vector.yaml:5:33; expected a vector of 3 components; found 2 components
name: x
module_types:
  m: { kind: revolute, axis: z }
chain: [ { module: m, joint: A, link: [1, 0] } ]
