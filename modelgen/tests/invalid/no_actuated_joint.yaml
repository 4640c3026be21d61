# expect: no_actuated_joint.yaml:5:1; the chain has no actuated joint
name: x
module_types:
  f: { kind: fixed }
chain: [ { module: f, joint: A } ]
