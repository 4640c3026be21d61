# expect: urdf_joint_clash.yaml:5:33; at `chain[0].fixed`; `B` gives the URDF joint `B`, which `B` at `chain[0].coordinate`
name: x
module_types:
  m: { kind: revolute, axis: z }
chain: [ { module: m, joint: A, fixed: B, coordinate: B } ]
