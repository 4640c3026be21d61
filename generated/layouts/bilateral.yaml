# Two of the paper's arms on one trunk (issue 18, part 1): the seven pin-motor
# modules of upper_limb.yaml (shoulder 3 DOF, elbow 1, wrist 3; absolute
# convention, eqs. 11-65), written once as the limb `arm` for the right side and
# instanced twice on the fixed trunk post: the right arm as written (suffix _r),
# the left arm its mirror image in the sagittal plane (suffix _l, the plane
# normal to the lateral axis y), with the same parameters, so that the same
# angles give mirror-image poses. Each arm carries the patient's arm segments,
# cuffs and handle (T_r, T_l); `end_jacobian` is the right handle's.
#
# The two arms share no moving body, so M's entries between a left and a right
# coordinate are structural zeros (the unrolled LDL^T skips them).
name: bilateral
doc: Two mirrored 7-DOF upper-limb arms (the paper's modules) on one trunk, 14 DOF.
convention: absolute
side: right
written_for: right
lateral_axis: y
gravity: [0, 0, -9.81]

# The sizes and lengths of upper_limb.yaml; see its comments for their sources.
sizes:
  small: child, body height 1.25 m
  medium: teen, body height 1.55 m
  large: adult, body height 1.75 m
default_size: medium

parameters:
  h_trunk: { doc: "trunk post height O->neck (seated shoulder height above the seat)", unit: m, small: 0.40, medium: 0.50, large: 0.58 }
  w_shoulder: { doc: "half the shoulder width: neck -> each arm's mounting post, along the lateral axis (0.129 H, half of Winter's shoulder width 0.259 H)", unit: m, small: 0.161, medium: 0.200, large: 0.226 }
  l1:  { doc: "each arm's base, its mounting post -> A", unit: m, small: 0.080, medium: 0.100, large: 0.110 }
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
    doc: The paper's pin-motor module (revolute joint, link, fixed joint, connector).
    kind: revolute
    friction: { viscous: b_joint, coulomb: fc_joint, smooth: v_joint }
  post:
    doc: A rigid post (no coordinate), from its joint point to its fixed point.
    kind: fixed

origin: O
chain:
  # The trunk: a rigid post from the floor point O up to the neck.
  - { module: post, joint: trunk, link: [0, 0, h_trunk], fixed: neck }

# One arm, written for the right side: every name below gets its branch's
# suffix (A -> A_r, theta1 -> theta1_r, upper_arm -> upper_arm_r).
limbs:
  arm:
    doc: The paper's shoulder (3 DOF), elbow (1 DOF) and wrist (3 DOF) with the patient's arm.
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

    points:
      - { name: upper_arm_cuff, on: E, offset: [0, 0, "0.5*(l6 + l7)"] }
      - { name: forearm_cuff, on: G, offset: ["0.5*(l8 + l9)", 0, 0] }

# Both arms hang from the neck, w_shoulder to the side (+y for the right arm,
# which reaches towards +y as in upper_limb.yaml) and l1 along x; the left arm
# is the mirror image of the limb as written, base included (-y).
branches:
  - { limb: arm, parent: neck, base: [l1, w_shoulder, 0], side: right, suffix: _r }
  - { limb: arm, parent: neck, base: [l1, w_shoulder, 0], side: left, suffix: _l }
end_effector: T_r

interaction_points: [upper_arm_cuff_r, forearm_cuff_r, T_r, upper_arm_cuff_l, forearm_cuff_l, T_l]
contacts:
  - { point: upper_arm_cuff_r, viscous: c_skin, coulomb: f_skin, smooth: 0.01 }
  - { point: forearm_cuff_r, viscous: c_skin, coulomb: f_skin, smooth: 0.01 }
  - { point: upper_arm_cuff_l, viscous: c_skin, coulomb: f_skin, smooth: 0.01 }
  - { point: forearm_cuff_l, viscous: c_skin, coulomb: f_skin, smooth: 0.01 }
