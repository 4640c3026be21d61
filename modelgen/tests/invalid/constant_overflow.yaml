# expect: constant_overflow.yaml:5:40; at `chain[0].link[0]`; expected a finite value of magnitude at most 1e9, found inf
name: x
module_types:
  m: { kind: revolute, axis: z }
chain: [ { module: m, joint: A, link: ["1e200*1e200", 0, 0] } ]
end: T
