# expect: duplicate_size.yaml:6:3; at `sizes.small`; duplicate size preset `small`, already defined at line 4
name: x
sizes:
  small: child
  large: adult
  small: teen
module_types:
  m: { kind: revolute, axis: z }
chain: [ { module: m, joint: A } ]
