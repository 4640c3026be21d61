# The modular upper-limb rehabilitation robot of Hasanlu & Siavashi
# ("Analytical Model of Modular Upper Limb Rehabilitation"), Fig. 10, Table 2
# and appendix eqs. 11-65: seven pin-motor modules (actuated joints A C E G M P R,
# coordinates theta1..theta7), each followed by a fixed joint (B D F H N Q S),
# from the ground-fixed origin O to the handle T.
#
# Lengths follow the paper's pattern: l1 is the base O->A; even lengths are the
# module links (A->B, C->D, ..., R->S) and odd ones the connectors
# (B->C, D->E, ..., S->T). With these vectors and axes the `absolute`
# convention reproduces the paper's self-consistent printed equations exactly,
# e.g. x_B = l1 - l2 cos(theta1), y_B = l2 sin(theta1) (eq. 29 with its theta2
# typo corrected). The axis signs are those the printed equations imply:
# theta1 about -z, theta2 about +x, theta3 about +y, theta4 about -y,
# theta5 about +y, theta6 about +z, theta7 about +x (Table 2 lists the same axis
# letters; it omits theta3, which eqs. 39-41 put about y).
name: upper_limb
doc: The paper's 7-DOF modular upper-limb robot (eqs. 11-65).
convention: absolute
side: right
written_for: right
lateral_axis: y
gravity: [0, 0, -9.81]

# Body heights 1.25 m (child), 1.55 m (teen), 1.75 m (adult). Segment lengths
# are Winter's anthropometric fractions of body height H (Biomechanics and
# Motor Control of Human Movement, 4th ed., Table 4.1): upper arm 0.186 H,
# forearm 0.146 H, hand 0.108 H. The upper arm spans E->G (l6 + l7, split
# 60/40 at the fixed joint F), the forearm G->M (l8 + l9, split 60/40 at H),
# the handle l14 is half the hand. The other lengths are motor-module housings
# and connectors, scaled with the module size used for each body size.
sizes:
  small: child, body height 1.25 m
  medium: teen, body height 1.55 m
  large: adult, body height 1.75 m
default_size: medium

parameters:
  l1:  { doc: "base O->A (mounting post to the first shoulder module)", unit: m, small: 0.080, medium: 0.100, large: 0.110 }
  l2:  { doc: "shoulder module 1 link A->B", unit: m, small: 0.060, medium: 0.070, large: 0.080 }
  l3:  { doc: "connector B->C", unit: m, small: 0.040, medium: 0.050, large: 0.050 }
  l4:  { doc: "shoulder module 2 link C->D", unit: m, small: 0.060, medium: 0.070, large: 0.080 }
  l5:  { doc: "connector D->E", unit: m, small: 0.040, medium: 0.050, large: 0.050 }
  l6:  { doc: "shoulder module 3 link E->F: 0.6 x upper arm (0.186 H)", unit: m, small: 0.1395, medium: 0.1730, large: 0.1953 }
  l7:  { doc: "upper-arm connector F->G: 0.4 x upper arm (0.186 H)", unit: m, small: 0.0930, medium: 0.1153, large: 0.1302 }
  l8:  { doc: "elbow module link G->H: 0.6 x forearm (0.146 H)", unit: m, small: 0.1095, medium: 0.1358, large: 0.1533 }
  l9:  { doc: "forearm connector H->M: 0.4 x forearm (0.146 H)", unit: m, small: 0.0730, medium: 0.0905, large: 0.1022 }
  l10: { doc: "wrist module 1 link M->N", unit: m, small: 0.030, medium: 0.035, large: 0.040 }
  l11: { doc: "connector N->P", unit: m, small: 0.020, medium: 0.025, large: 0.030 }
  l12: { doc: "wrist module 2 link P->Q", unit: m, small: 0.030, medium: 0.035, large: 0.040 }
  l13: { doc: "connector Q->R", unit: m, small: 0.020, medium: 0.025, large: 0.030 }
  l14: { doc: "wrist module 3 link R->S: 0.5 x hand (0.108 H)", unit: m, small: 0.0675, medium: 0.0837, large: 0.0945 }
  l15: { doc: "handle connector S->T", unit: m, small: 0.020, medium: 0.025, large: 0.030 }
  # --- dynamics (the paper's eq. 18) ---
  body_mass: { doc: "patient body mass (CDC growth-chart medians for the heights above, rounded)", unit: kg, small: 25, medium: 50, large: 75 }
  m_motor: { doc: "pin-motor module: motor and link mass, per module", unit: kg, small: 0.35, medium: 0.45, large: 0.55 }
  m_conn: { doc: "connector mass, per module", unit: kg, small: 0.08, medium: 0.10, large: 0.12 }
  r_mod: { doc: "module housing radius (for the inertia about the link axis)", unit: m, small: 0.025, medium: 0.030, large: 0.035 }
  b_joint: { doc: "viscous joint friction (tau_r)", unit: N m s/rad, small: 0.02, medium: 0.03, large: 0.04 }
  fc_joint: { doc: "Coulomb joint friction (tau_r)", unit: N m, small: 0.05, medium: 0.08, large: 0.10 }
  v_joint: { doc: "velocity scale of the smooth Coulomb law tanh(qd / v_joint); 0.1 rad/s keeps the light wrist resolvable by a 1 kHz explicit integrator (fc / (v_joint M_ii) dt < 2.8)", unit: rad/s, value: 0.1 }
  c_skin: { doc: "viscous skin friction at the cuffs (tau_s)", unit: N s/m, value: 0.5 }
  f_skin: { doc: "Coulomb skin friction at the cuffs (tau_s)", unit: N, value: 0.3 }

module_types:
  pin_motor:
    doc: >
      The paper's pin-motor module: a motor driving a revolute joint, its link
      to a fixed joint, and the connector to the next module. The same type
      serves at the shoulder, the elbow and the wrist.
    kind: revolute
    friction: { viscous: b_joint, coulomb: fc_joint, smooth: v_joint }

origin: O
base: [l1, 0, 0]
chain:
  # shoulder, 3 DOF
  - { module: pin_motor, joint: A, coordinate: theta1, axis: -z, link: [-l2, 0, 0], fixed: B, connector: [0, 0, l3],
      link_body: { mass: m_motor, com: ["-l2/2", 0, 0], inertia: ["m_motor*r_mod*r_mod/2", "m_motor*(l2*l2/12 + r_mod*r_mod/4)", "m_motor*(l2*l2/12 + r_mod*r_mod/4)"] },
      connector_body: { mass: m_conn, com: [0, 0, "l3/2"], inertia: ["m_conn*(l3*l3/12 + r_mod*r_mod/4)", "m_conn*(l3*l3/12 + r_mod*r_mod/4)", "m_conn*r_mod*r_mod/2"] } }
  - { module: pin_motor, joint: C, coordinate: theta2, axis: x,  link: [0, l4, 0],  fixed: D, connector: [l5, 0, 0],
      link_body: { mass: m_motor, com: [0, "l4/2", 0], inertia: ["m_motor*(l4*l4/12 + r_mod*r_mod/4)", "m_motor*r_mod*r_mod/2", "m_motor*(l4*l4/12 + r_mod*r_mod/4)"] },
      connector_body: { mass: m_conn, com: ["l5/2", 0, 0], inertia: ["m_conn*r_mod*r_mod/2", "m_conn*(l5*l5/12 + r_mod*r_mod/4)", "m_conn*(l5*l5/12 + r_mod*r_mod/4)"] } }
  - { module: pin_motor, joint: E, coordinate: theta3, axis: y,  link: [0, 0, l6],  fixed: F, connector: [0, 0, l7],
      link_body: { mass: m_motor, com: [0, 0, "l6/2"], inertia: ["m_motor*(l6*l6/12 + r_mod*r_mod/4)", "m_motor*(l6*l6/12 + r_mod*r_mod/4)", "m_motor*r_mod*r_mod/2"] },
      connector_body: { mass: m_conn, com: [0, 0, "l7/2"], inertia: ["m_conn*(l7*l7/12 + r_mod*r_mod/4)", "m_conn*(l7*l7/12 + r_mod*r_mod/4)", "m_conn*r_mod*r_mod/2"] } }
  # elbow, 1 DOF
  - { module: pin_motor, joint: G, coordinate: theta4, axis: -y, link: [l8, 0, 0],  fixed: H, connector: [l9, 0, 0],
      link_body: { mass: m_motor, com: ["l8/2", 0, 0], inertia: ["m_motor*r_mod*r_mod/2", "m_motor*(l8*l8/12 + r_mod*r_mod/4)", "m_motor*(l8*l8/12 + r_mod*r_mod/4)"] },
      connector_body: { mass: m_conn, com: ["l9/2", 0, 0], inertia: ["m_conn*r_mod*r_mod/2", "m_conn*(l9*l9/12 + r_mod*r_mod/4)", "m_conn*(l9*l9/12 + r_mod*r_mod/4)"] } }
  # wrist, 3 DOF
  - { module: pin_motor, joint: M, coordinate: theta5, axis: y,  link: [0, 0, l10], fixed: N, connector: [0, l11, 0],
      link_body: { mass: m_motor, com: [0, 0, "l10/2"], inertia: ["m_motor*(l10*l10/12 + r_mod*r_mod/4)", "m_motor*(l10*l10/12 + r_mod*r_mod/4)", "m_motor*r_mod*r_mod/2"] },
      connector_body: { mass: m_conn, com: [0, "l11/2", 0], inertia: ["m_conn*(l11*l11/12 + r_mod*r_mod/4)", "m_conn*r_mod*r_mod/2", "m_conn*(l11*l11/12 + r_mod*r_mod/4)"] } }
  - { module: pin_motor, joint: P, coordinate: theta6, axis: z,  link: [l12, 0, 0], fixed: Q, connector: [0, 0, l13],
      link_body: { mass: m_motor, com: ["l12/2", 0, 0], inertia: ["m_motor*r_mod*r_mod/2", "m_motor*(l12*l12/12 + r_mod*r_mod/4)", "m_motor*(l12*l12/12 + r_mod*r_mod/4)"] },
      connector_body: { mass: m_conn, com: [0, 0, "l13/2"], inertia: ["m_conn*(l13*l13/12 + r_mod*r_mod/4)", "m_conn*(l13*l13/12 + r_mod*r_mod/4)", "m_conn*r_mod*r_mod/2"] } }
  - { module: pin_motor, joint: R, coordinate: theta7, axis: x,  link: [0, l14, 0], fixed: S, connector: [-l15, 0, 0],
      link_body: { mass: m_motor, com: [0, "l14/2", 0], inertia: ["m_motor*(l14*l14/12 + r_mod*r_mod/4)", "m_motor*r_mod*r_mod/2", "m_motor*(l14*l14/12 + r_mod*r_mod/4)"] },
      connector_body: { mass: m_conn, com: ["-l15/2", 0, 0], inertia: ["m_conn*r_mod*r_mod/2", "m_conn*(l15*l15/12 + r_mod*r_mod/4)", "m_conn*(l15*l15/12 + r_mod*r_mod/4)"] } }
end: T

# The patient's arm segments, from Winter's anthropometric table (Biomechanics
# and Motor Control of Human Movement, Table 4.1): mass fractions of body mass
# 0.028 (upper arm), 0.016 (forearm), 0.006 (hand); centre of mass at 0.436,
# 0.430, 0.506 of the segment length from the proximal joint; radius of
# gyration about the centre of mass 0.322, 0.303, 0.297 of the length. About
# the long axis, de Leva's (1996) ratios 0.158, 0.121, 0.401. The upper arm
# spans E->G (l6 + l7), the forearm G->M (l8 + l9), the hand 2 l14 from R.
bodies:
  - name: upper_arm
    on: E
    mass: "0.028*body_mass"
    com: [0, 0, "0.436*(l6 + l7)"]
    inertia: ["0.028*body_mass*(0.322*(l6 + l7))*(0.322*(l6 + l7))", "0.028*body_mass*(0.322*(l6 + l7))*(0.322*(l6 + l7))", "0.028*body_mass*(0.158*(l6 + l7))*(0.158*(l6 + l7))"]
  - name: forearm
    on: G
    mass: "0.016*body_mass"
    com: ["0.430*(l8 + l9)", 0, 0]
    inertia: ["0.016*body_mass*(0.121*(l8 + l9))*(0.121*(l8 + l9))", "0.016*body_mass*(0.303*(l8 + l9))*(0.303*(l8 + l9))", "0.016*body_mass*(0.303*(l8 + l9))*(0.303*(l8 + l9))"]
  - name: hand
    on: R
    mass: "0.006*body_mass"
    com: [0, "0.506*2*l14", 0]
    inertia: ["0.006*body_mass*(0.297*2*l14)*(0.297*2*l14)", "0.006*body_mass*(0.401*2*l14)*(0.401*2*l14)", "0.006*body_mass*(0.297*2*l14)*(0.297*2*l14)"]

# Cuffs strapping the upper arm and forearm to the robot, and the handle T:
# the paper's interaction points (J1^T Gamma1, J2^T Gamma2, and the handle).
points:
  - { name: upper_arm_cuff, on: E, offset: [0, 0, "0.5*(l6 + l7)"] }
  - { name: forearm_cuff, on: G, offset: ["0.5*(l8 + l9)", 0, 0] }
interaction_points: [upper_arm_cuff, forearm_cuff, T]

# The paper's tau_s, friction between the links' skin and the robot, at the cuffs.
contacts:
  - { point: upper_arm_cuff, viscous: c_skin, coulomb: f_skin, smooth: 0.01 }
  - { point: forearm_cuff, viscous: c_skin, coulomb: f_skin, smooth: 0.01 }
