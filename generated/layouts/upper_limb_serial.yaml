# SERIAL TWIN of upper_limb.yaml: identical but for name, doc and convention
# (a test checks this). Each angle is relative to the previous link, as in URDF.
#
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
name: upper_limb_serial
doc: The paper's 7-DOF robot as a serial chain (URDF-style), same zero pose and axes.
convention: serial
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

module_types:
  pin_motor:
    doc: >
      The paper's pin-motor module: a motor driving a revolute joint, its link
      to a fixed joint, and the connector to the next module. The same type
      serves at the shoulder, the elbow and the wrist.
    kind: revolute

origin: O
base: [l1, 0, 0]
chain:
  # shoulder, 3 DOF
  - { module: pin_motor, joint: A, coordinate: theta1, axis: -z, link: [-l2, 0, 0], fixed: B, connector: [0, 0, l3] }
  - { module: pin_motor, joint: C, coordinate: theta2, axis: x,  link: [0, l4, 0],  fixed: D, connector: [l5, 0, 0] }
  - { module: pin_motor, joint: E, coordinate: theta3, axis: y,  link: [0, 0, l6],  fixed: F, connector: [0, 0, l7] }
  # elbow, 1 DOF
  - { module: pin_motor, joint: G, coordinate: theta4, axis: -y, link: [l8, 0, 0],  fixed: H, connector: [l9, 0, 0] }
  # wrist, 3 DOF
  - { module: pin_motor, joint: M, coordinate: theta5, axis: y,  link: [0, 0, l10], fixed: N, connector: [0, l11, 0] }
  - { module: pin_motor, joint: P, coordinate: theta6, axis: z,  link: [l12, 0, 0], fixed: Q, connector: [0, 0, l13] }
  - { module: pin_motor, joint: R, coordinate: theta7, axis: x,  link: [0, l14, 0], fixed: S, connector: [-l15, 0, 0] }
end: T
