# expect: connector_body_without_fixed.yaml:6:28; a `fixed:` point for the connector body
name: x
module_types:
  m: { kind: revolute, axis: z }
chain:
  - { module: m, joint: A, connector_body: { mass: 1 } }
