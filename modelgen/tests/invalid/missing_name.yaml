# expect: missing_name.yaml:2:1; missing required key `name`
module_types:
  m: { kind: revolute, axis: z }
chain: [ { module: m, joint: A } ]
