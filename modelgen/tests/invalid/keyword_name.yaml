# expect: keyword_name.yaml:2:1; a model name that is a Rust identifier; `fn`
name: fn
module_types:
  m: { kind: revolute, axis: z }
chain: [ { module: m, joint: A } ]
