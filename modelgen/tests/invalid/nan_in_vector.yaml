# expect: nan_in_vector.yaml:5:45; at `chain[0].link[1]`; expected a finite number, found .nan
name: x
module_types:
  m: { kind: revolute, axis: z }
chain: [ { module: m, joint: A, link: [0.1, .nan, 0] } ]
