# expect: infinite_axis.yaml:5:43; at `chain[0].axis[1]`; expected a finite number, found the number .inf
name: x
module_types:
  m: { kind: revolute }
chain: [ { module: m, joint: A, axis: [0, .inf, 0] } ]
