# expect: unknown_friction_key.yaml:5:45; unknown key `viscus`; did you mean `viscous`?
name: x
module_types:
  m: { kind: revolute, axis: z }
chain: [ { module: m, joint: A, friction: { viscus: 1 } } ]
