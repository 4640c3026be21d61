# expect: joint_named_ground.yaml:5:23; at `chain[0].joint`; other than `ground`; rename the joint
name: x
module_types:
  m: { kind: revolute, axis: z }
chain: [ { module: m, joint: ground } ]
