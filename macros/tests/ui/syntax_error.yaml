name: arm
module_types:
  pin: { kind: revolute, axis: z
chain:
  - { module: pin, joint: A }
