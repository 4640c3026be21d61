# Shoulder (3 DOF) + elbow (1 DOF): the paper's joints A, C, E, G as a serial
# chain, ending at the wrist point M; a cuff point on the upper arm.
name: shoulder_elbow
doc: Shoulder and elbow modules, 4 DOF (the paper's joints A, C, E, G).
convention: serial
sizes:
  small: child, body height 1.25 m
  medium: teen, body height 1.55 m
  large: adult, body height 1.75 m
parameters:
  l1:  { doc: "base O->A", unit: m, small: 0.080, medium: 0.100, large: 0.110 }
  l2:  { doc: "shoulder module 1 link A->B", unit: m, small: 0.060, medium: 0.070, large: 0.080 }
  l3:  { doc: "connector B->C", unit: m, small: 0.040, medium: 0.050, large: 0.050 }
  l4:  { doc: "shoulder module 2 link C->D", unit: m, small: 0.060, medium: 0.070, large: 0.080 }
  l5:  { doc: "connector D->E", unit: m, small: 0.040, medium: 0.050, large: 0.050 }
  l6:  { doc: "shoulder module 3 link E->F: 0.6 x upper arm (0.186 H)", unit: m, small: 0.1395, medium: 0.1730, large: 0.1953 }
  l7:  { doc: "upper-arm connector F->G: 0.4 x upper arm (0.186 H)", unit: m, small: 0.0930, medium: 0.1153, large: 0.1302 }
  l8:  { doc: "elbow module link G->H: 0.6 x forearm (0.146 H)", unit: m, small: 0.1095, medium: 0.1358, large: 0.1533 }
  l9:  { doc: "forearm connector H->M: 0.4 x forearm (0.146 H)", unit: m, small: 0.0730, medium: 0.0905, large: 0.1022 }
  m_motor: { doc: "pin-motor module: motor and link mass, per module", unit: kg, small: 0.35, medium: 0.45, large: 0.55 }
  m_conn: { doc: "connector mass, per module", unit: kg, small: 0.08, medium: 0.10, large: 0.12 }
  r_mod: { doc: "module housing radius (for the inertia about the link axis)", unit: m, small: 0.025, medium: 0.030, large: 0.035 }
  b_joint: { doc: "viscous joint friction (tau_r)", unit: N m s/rad, small: 0.02, medium: 0.03, large: 0.04 }
  fc_joint: { doc: "Coulomb joint friction (tau_r)", unit: N m, small: 0.05, medium: 0.08, large: 0.10 }
module_types:
  pin_motor: { doc: "motor, revolute joint, link and connector", kind: revolute, friction: { viscous: b_joint, coulomb: fc_joint } }
base: [l1, 0, 0]
chain:
  - { module: pin_motor, joint: A, coordinate: theta1, axis: -z, link: [-l2, 0, 0], fixed: B, connector: [0, 0, l3],
      link_body: { mass: m_motor, com: ["-l2/2", 0, 0], inertia: ["m_motor*r_mod*r_mod/2", "m_motor*(l2*l2/12 + r_mod*r_mod/4)", "m_motor*(l2*l2/12 + r_mod*r_mod/4)"] },
      connector_body: { mass: m_conn, com: [0, 0, "l3/2"], inertia: ["m_conn*(l3*l3/12 + r_mod*r_mod/4)", "m_conn*(l3*l3/12 + r_mod*r_mod/4)", "m_conn*r_mod*r_mod/2"] } }
  - { module: pin_motor, joint: C, coordinate: theta2, axis: x,  link: [0, l4, 0],  fixed: D, connector: [l5, 0, 0],
      link_body: { mass: m_motor, com: [0, "l4/2", 0], inertia: ["m_motor*(l4*l4/12 + r_mod*r_mod/4)", "m_motor*r_mod*r_mod/2", "m_motor*(l4*l4/12 + r_mod*r_mod/4)"] },
      connector_body: { mass: m_conn, com: ["l5/2", 0, 0], inertia: ["m_conn*r_mod*r_mod/2", "m_conn*(l5*l5/12 + r_mod*r_mod/4)", "m_conn*(l5*l5/12 + r_mod*r_mod/4)"] } }
  - { module: pin_motor, joint: E, coordinate: theta3, axis: y,  link: [0, 0, l6],  fixed: F, connector: [0, 0, l7],
      link_body: { mass: m_motor, com: [0, 0, "l6/2"], inertia: ["m_motor*(l6*l6/12 + r_mod*r_mod/4)", "m_motor*(l6*l6/12 + r_mod*r_mod/4)", "m_motor*r_mod*r_mod/2"] },
      connector_body: { mass: m_conn, com: [0, 0, "l7/2"], inertia: ["m_conn*(l7*l7/12 + r_mod*r_mod/4)", "m_conn*(l7*l7/12 + r_mod*r_mod/4)", "m_conn*r_mod*r_mod/2"] } }
  - { module: pin_motor, joint: G, coordinate: theta4, axis: -y, link: [l8, 0, 0],  fixed: H, connector: [l9, 0, 0],
      link_body: { mass: m_motor, com: ["l8/2", 0, 0], inertia: ["m_motor*r_mod*r_mod/2", "m_motor*(l8*l8/12 + r_mod*r_mod/4)", "m_motor*(l8*l8/12 + r_mod*r_mod/4)"] },
      connector_body: { mass: m_conn, com: ["l9/2", 0, 0], inertia: ["m_conn*r_mod*r_mod/2", "m_conn*(l9*l9/12 + r_mod*r_mod/4)", "m_conn*(l9*l9/12 + r_mod*r_mod/4)"] } }
end: M
points:
  - { name: upper_arm_cuff, on: F, offset: [0, 0, "-l6/2"] }
