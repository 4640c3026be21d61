# elbow_large.yaml with a heavier forearm (a point mass) and more viscous friction, for the macro's tests.
# Identified parameters of layout `elbow` (right arm, size `large`): every moving body's whole inertia and the friction.
# Each body is a moving body's rigid group (what fixed joints weld to it), named by its joint:
# mass [kg], com from the joint's point [m] and inertia about the com [kg m^2],
# [xx, yy, zz, xy, xz, yz], in the body frame (parallel to the ground frame at q = 0).
# Use it with any layout command (`modelgen eval LAYOUT --identified FILE ...`),
# `Builder::identified(FILE)` in build.rs or `model!(LAYOUT, identified = FILE)`.
identified:
  layout: elbow
  side: right
  size: large
  only: all
bodies:
  - { joint: G, mass: 2.5, com: [0.2, 0.0, 0.0], inertia: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0] }
joint_friction:
  - { joint: G, viscous: 0.5, coulomb: 0.1 }
skin_friction: []
