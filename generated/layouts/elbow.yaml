# The elbow configuration: one pin-motor module (the paper's joint G, theta4)
# driving the forearm, with the module's fixed joint H and the forearm
# connector to the wrist point M. Lengths as in upper_limb.yaml.
name: elbow
doc: Elbow rehabilitation module, 1 DOF (the paper's joint G).
convention: serial
gravity: [0, 0, -9.81]
sizes:
  small: child, body height 1.25 m
  medium: teen, body height 1.55 m
  large: adult, body height 1.75 m
parameters:
  l8: { doc: "elbow module link G->H: 0.6 x forearm (0.146 H)", unit: m, small: 0.1095, medium: 0.1358, large: 0.1533 }
  l9: { doc: "forearm connector H->M: 0.4 x forearm (0.146 H)", unit: m, small: 0.0730, medium: 0.0905, large: 0.1022 }
  m_motor: { doc: "pin-motor module: motor and link mass, per module", unit: kg, small: 0.35, medium: 0.45, large: 0.55 }
  m_conn: { doc: "connector mass, per module", unit: kg, small: 0.08, medium: 0.10, large: 0.12 }
  r_mod: { doc: "module housing radius (for the inertia about the link axis)", unit: m, small: 0.025, medium: 0.030, large: 0.035 }
  b_joint: { doc: "viscous joint friction (tau_r)", unit: N m s/rad, small: 0.02, medium: 0.03, large: 0.04 }
  fc_joint: { doc: "Coulomb joint friction (tau_r)", unit: N m, small: 0.05, medium: 0.08, large: 0.10 }
module_types:
  pin_motor: { doc: "motor, revolute joint, link and connector", kind: revolute, friction: { viscous: b_joint, coulomb: fc_joint } }
origin: G0
chain:
  - { module: pin_motor, joint: G, coordinate: theta4, axis: -y, link: [l8, 0, 0], fixed: H, connector: [l9, 0, 0],
      link_body: { mass: m_motor, com: ["l8/2", 0, 0], inertia: ["m_motor*r_mod*r_mod/2", "m_motor*(l8*l8/12 + r_mod*r_mod/4)", "m_motor*(l8*l8/12 + r_mod*r_mod/4)"] },
      connector_body: { mass: m_conn, com: ["l9/2", 0, 0], inertia: ["m_conn*r_mod*r_mod/2", "m_conn*(l9*l9/12 + r_mod*r_mod/4)", "m_conn*(l9*l9/12 + r_mod*r_mod/4)"] } }
end: M
points:
  - { name: forearm_cuff, on: H, offset: [0, 0, 0.03] }
