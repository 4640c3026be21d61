# expect: division_by_zero.yaml:8:40; at `chain[0].link[0]`; expected a finite value of magnitude at most 1e9, found inf for size `small`; a division by a parameter that is zero?
name: x
sizes: { small: child, large: adult }
parameters:
  l: { small: 0, large: 0.3 }
module_types:
  m: { kind: revolute, axis: z }
chain: [ { module: m, joint: A, link: ["1/l", 0, 0] } ]
