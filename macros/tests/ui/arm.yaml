# A valid two-module arm for the macro's compile-fail tests.
name: arm
sizes: { small: child, large: adult }
parameters:
  l: { small: 0.25, large: 0.3 }
module_types:
  pin: { kind: revolute, axis: z, link: [l, 0, 0] }
chain:
  - { module: pin, joint: A }
  - { module: pin, joint: B, axis: y }
end: T
