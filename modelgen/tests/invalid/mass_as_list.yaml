# expect: mass_as_list.yaml:5:46; at `chain[0].link_body.mass`; expected a number or a parameter expression, found a list of 2 items
name: x
module_types:
  m: { kind: revolute, axis: z }
chain: [ { module: m, joint: A, link_body: { mass: [1, 2] } } ]
