# expect: duplicate_top_key.yaml:6:1; at `name`; duplicate key `name`, already defined at line 2; a mapping lists each key once
name: x
module_types:
  m: { kind: revolute, axis: z }
chain: [ { module: m, joint: A } ]
name: y
