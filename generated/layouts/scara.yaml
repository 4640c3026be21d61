# The paper's SCARA arm, RRPR (eq. 1): two revolute joints about z with links
# d1 and d2 along x, a prismatic joint along z (Z = P) and a revolute wrist
# about z. Eq. 1: X = d2 cos(theta1 + theta2) + d1 cos(theta1),
# Y = d2 sin(theta1 + theta2) + d1 sin(theta1), Z = P.
name: scara
doc: The paper's SCARA arm (RRPR, eq. 1), serial chain.
convention: serial
parameters:
  d1: { doc: "first link length", unit: m, value: 0.35 }
  d2: { doc: "second link length", unit: m, value: 0.25 }
module_types:
  rotary: { doc: "revolute joint about z", kind: revolute, axis: z }
  slider: { doc: "prismatic joint along z", kind: prismatic, axis: z }
chain:
  - { module: rotary, joint: J1, coordinate: theta1, link: [d1, 0, 0] }
  - { module: rotary, joint: J2, coordinate: theta2, link: [d2, 0, 0] }
  - { module: slider, joint: J3, coordinate: P }
  - { module: rotary, joint: J4, coordinate: theta4 }
end: E
