# The wrist configuration: three pin-motor modules (the paper's joints M, P, R;
# theta5..theta7) from the forearm end to the handle T, as a serial chain.
name: wrist
doc: Wrist rehabilitation modules, 3 DOF (the paper's joints M, P, R), serial chain.
convention: serial
sizes:
  small: child, body height 1.25 m
  medium: teen, body height 1.55 m
  large: adult, body height 1.75 m
parameters:
  l10: { doc: "wrist module 1 link M->N", unit: m, small: 0.030, medium: 0.035, large: 0.040 }
  l11: { doc: "connector N->P", unit: m, small: 0.020, medium: 0.025, large: 0.030 }
  l12: { doc: "wrist module 2 link P->Q", unit: m, small: 0.030, medium: 0.035, large: 0.040 }
  l13: { doc: "connector Q->R", unit: m, small: 0.020, medium: 0.025, large: 0.030 }
  l14: { doc: "wrist module 3 link R->S: 0.5 x hand (0.108 H)", unit: m, small: 0.0675, medium: 0.0837, large: 0.0945 }
  l15: { doc: "handle connector S->T", unit: m, small: 0.020, medium: 0.025, large: 0.030 }
module_types:
  pin_motor: { doc: "motor, revolute joint, link and connector", kind: revolute }
origin: M0
chain:
  - { module: pin_motor, joint: M, coordinate: theta5, axis: y, link: [0, 0, l10], fixed: N, connector: [0, l11, 0] }
  - { module: pin_motor, joint: P, coordinate: theta6, axis: z, link: [l12, 0, 0], fixed: Q, connector: [0, 0, l13] }
  - { module: pin_motor, joint: R, coordinate: theta7, axis: x, link: [0, l14, 0], fixed: S, connector: [-l15, 0, 0] }
end: T
