# expect: wrong_type_link.yaml:5:39; at `chain[0].link`; expected a list, found string "0.1, 0, 0"; write a vector of 3 components
name: x
module_types:
  m: { kind: revolute, axis: z }
chain: [ { module: m, joint: A, link: "0.1, 0, 0" } ]
