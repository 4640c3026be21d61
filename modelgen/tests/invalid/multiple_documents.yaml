# expect: multiple_documents.yaml:6:1; more than one document; remove the `---` separator
name: x
module_types:
  m: { kind: revolute, axis: z }
chain: [ { module: m, joint: A } ]
---
name: y
