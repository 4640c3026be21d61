# The paper's SCARA arm, RRPR (eq. 1): two revolute joints about z with links
# d1 and d2 along x, a prismatic joint along z (Z = P) and a revolute wrist
# about z. Eq. 1: X = d2 cos(theta1 + theta2) + d1 cos(theta1),
# Y = d2 sin(theta1 + theta2) + d1 sin(theta1), Z = P.
name: scara
doc: The paper's SCARA arm (RRPR, eq. 1).
convention: serial
parameters:
  d1: { doc: "first link length", unit: m, value: 0.35 }
  d2: { doc: "second link length", unit: m, value: 0.25 }
  m1: { doc: "first link mass", unit: kg, value: 2.0 }
  m2: { doc: "second link mass", unit: kg, value: 1.5 }
  m3: { doc: "quill (prismatic) mass", unit: kg, value: 0.5 }
  m4: { doc: "tool mass", unit: kg, value: 0.2 }
  m_obj: { doc: "grasped object mass", unit: kg, value: 0.3 }
module_types:
  rotary: { doc: "revolute joint about z", kind: revolute, axis: z }
  slider: { doc: "prismatic joint along z", kind: prismatic, axis: z }
chain:
  - { module: rotary, joint: J1, coordinate: theta1, link: [d1, 0, 0],
      link_body: { mass: m1, com: ["d1/2", 0, 0], inertia: ["0.001*m1", "m1*d1*d1/12", "m1*d1*d1/12"] } }
  - { module: rotary, joint: J2, coordinate: theta2, link: [d2, 0, 0],
      link_body: { mass: m2, com: ["d2/2", 0, 0], inertia: ["0.001*m2", "m2*d2*d2/12", "m2*d2*d2/12"] } }
  - { module: slider, joint: J3, coordinate: P, friction: { viscous: 2.0, coulomb: 1.0 },
      link_body: { mass: m3, com: [0, 0, -0.1], inertia: [0.002, 0.002, 0.0001] } }
  - { module: rotary, joint: J4, coordinate: theta4, friction: { viscous: 0.01 },
      link_body: { mass: m4, com: [0.01, 0, -0.02], inertia: [0.0002, 0.0003, 0.00015, 0.00001, 0, 0] } }
end: E
interaction_points: [E]
# Named masks of the combined dynamics (the paper's problem 3), each emitted
# as an unrolled hybrid_dynamics_<name>: the coordinates whose torque is given.
hybrid:
  - { name: passive_tool, doc: "the tool turns freely", torque_joints: [theta4] }
  - { name: free_arm, doc: "the two arm joints back-driven", torque_joints: [theta1, theta2] }
# The paper's grasp (eqs. 7-8): an object of mass m_obj held between two jaws
# at the end point E, the jaws closing along the tool's x; the contact is a
# spring of 20 kN/m, the friction coefficient unknown within [0.3, 0.6].
grasp:
  doc: the object between the two jaws
  mass: m_obj
  axis: x
  stiffness: 20000
  mu: [0.3, 0.6]
  point: E
