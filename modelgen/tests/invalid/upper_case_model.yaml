# expect: upper_case_model.yaml:2:1; at `name`; a model name in lower case; rename it to `myarm`
name: MyArm
module_types:
  m: { kind: revolute, axis: z }
chain: [ { module: m, joint: A } ]
