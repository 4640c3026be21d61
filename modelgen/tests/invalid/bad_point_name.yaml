# expect: bad_point_name.yaml:5:23; at `chain[0].joint`; a point name that is a Rust identifier; found `A-1`
name: x
module_types:
  m: { kind: revolute, axis: z }
chain: [ { module: m, joint: A-1 } ]
