# The wrist configuration: three pin-motor modules (the paper's joints M, P, R;
# theta5..theta7) from the forearm end to the handle T, as a serial chain.
name: wrist
doc: Wrist rehabilitation modules, 3 DOF (the paper's joints M, P, R).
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
  m_motor: { doc: "pin-motor module: motor and link mass, per module", unit: kg, small: 0.35, medium: 0.45, large: 0.55 }
  m_conn: { doc: "connector mass, per module", unit: kg, small: 0.08, medium: 0.10, large: 0.12 }
  r_mod: { doc: "module housing radius (for the inertia about the link axis)", unit: m, small: 0.025, medium: 0.030, large: 0.035 }
  b_joint: { doc: "viscous joint friction (tau_r)", unit: N m s/rad, small: 0.02, medium: 0.03, large: 0.04 }
  fc_joint: { doc: "Coulomb joint friction (tau_r)", unit: N m, small: 0.05, medium: 0.08, large: 0.10 }
module_types:
  pin_motor: { doc: "motor, revolute joint, link and connector", kind: revolute, friction: { viscous: b_joint, coulomb: fc_joint } }
origin: M0
chain:
  - { module: pin_motor, joint: M, coordinate: theta5, axis: y, link: [0, 0, l10], fixed: N, connector: [0, l11, 0],
      link_body: { mass: m_motor, com: [0, 0, "l10/2"], inertia: ["m_motor*(l10*l10/12 + r_mod*r_mod/4)", "m_motor*(l10*l10/12 + r_mod*r_mod/4)", "m_motor*r_mod*r_mod/2"] },
      connector_body: { mass: m_conn, com: [0, "l11/2", 0], inertia: ["m_conn*(l11*l11/12 + r_mod*r_mod/4)", "m_conn*r_mod*r_mod/2", "m_conn*(l11*l11/12 + r_mod*r_mod/4)"] } }
  - { module: pin_motor, joint: P, coordinate: theta6, axis: z, link: [l12, 0, 0], fixed: Q, connector: [0, 0, l13],
      link_body: { mass: m_motor, com: ["l12/2", 0, 0], inertia: ["m_motor*r_mod*r_mod/2", "m_motor*(l12*l12/12 + r_mod*r_mod/4)", "m_motor*(l12*l12/12 + r_mod*r_mod/4)"] },
      connector_body: { mass: m_conn, com: [0, 0, "l13/2"], inertia: ["m_conn*(l13*l13/12 + r_mod*r_mod/4)", "m_conn*(l13*l13/12 + r_mod*r_mod/4)", "m_conn*r_mod*r_mod/2"] } }
  - { module: pin_motor, joint: R, coordinate: theta7, axis: x, link: [0, l14, 0], fixed: S, connector: [-l15, 0, 0],
      link_body: { mass: m_motor, com: [0, "l14/2", 0], inertia: ["m_motor*(l14*l14/12 + r_mod*r_mod/4)", "m_motor*r_mod*r_mod/2", "m_motor*(l14*l14/12 + r_mod*r_mod/4)"] },
      connector_body: { mass: m_conn, com: ["-l15/2", 0, 0], inertia: ["m_conn*r_mod*r_mod/2", "m_conn*(l15*l15/12 + r_mod*r_mod/4)", "m_conn*(l15*l15/12 + r_mod*r_mod/4)"] } }
end: T
