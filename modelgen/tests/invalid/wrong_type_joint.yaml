# expect: wrong_type_joint.yaml:5:30; at `chain[0].joint`; expected a string, found a list; write a point name such as `A`
name: x
module_types:
  m: { kind: revolute, axis: z }
chain: [ { module: m, joint: [A, B] } ]
