# expect: unknown_top_key.yaml:2:1; unknown key `chian`; did you mean `chain`?
chian: []
name: x
module_types:
  m: { kind: revolute, axis: z }
