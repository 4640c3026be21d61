# expect: infinite_gravity.yaml:3:17; at `gravity[2]`; expected a finite number, found -.inf
name: x
gravity: [0, 0, -.inf]
module_types:
  m: { kind: revolute, axis: z }
chain: [ { module: m, joint: A } ]
