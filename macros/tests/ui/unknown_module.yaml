# An invalid layout: the chain names a module type that is not defined.
name: arm
module_types:
  pin: { kind: revolute, axis: z }
chain:
  - { module: pin, joint: A }
  - { module: pni, joint: B }
