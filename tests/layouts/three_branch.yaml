# A tree with three branches from one moving body (issue 18): a trunk turning
# about z carries a passive-looking head slider (an inline `parent:` branch)
# and two arms instanced from one limb, the left one mirrored. Inside the limb
# a finger hangs from the wrist's fixed point (a branch within a branch).
# Skew axes, products of inertia, a prismatic joint and an offset base make
# every term of the model non-trivial; the trunk couples to everything, the
# head and the two arms to nothing but the trunk (M's structural zeros).
# The serial convention; three_branch_absolute.yaml is the same tree in the
# absolute one. Compared with the reference in tests/tests/tree.rs.
name: three_branch
doc: A turning trunk with a head slider and two mirrored arms with fingers (tree test layout).
convention: serial
lateral_axis: y
parameters:
  h: { doc: "trunk height", unit: m, value: 0.45 }
  w: { doc: "half the shoulder width", unit: m, value: 0.18 }
  m_link: { doc: "arm link mass", unit: kg, value: 0.9 }
  b: { doc: "viscous joint friction", unit: N m s/rad, value: 0.02 }
  fc: { doc: "Coulomb joint friction", unit: N m, value: 0.05 }
module_types:
  rotary: { doc: "a revolute module", kind: revolute, friction: { viscous: b, coulomb: fc, smooth: 0.1 } }
  slider: { doc: "a prismatic module", kind: prismatic, axis: z }
  mount: { doc: "a rigid mount", kind: fixed }
base: [0.02, -0.01, 0.1]
chain:
  - { module: rotary, joint: waist, coordinate: psi, axis: z, link: [0, 0.01, h], fixed: neck, connector: [0, 0, 0.05],
      link_body: { mass: 6.0, com: [0.01, 0, "h/2"], inertia: [0.30, 0.28, 0.05, 0.004, -0.003, 0.002] } }
  - { module: slider, joint: head, coordinate: lift, parent: neck, base: [0.01, 0, 0.02], link: [0.03, 0, 0.12],
      link_body: { mass: 1.3, com: [0.02, 0.01, 0.06], inertia: [0.006, 0.005, 0.004, 0.0003, 0.0002, -0.0001] } }
limbs:
  arm:
    doc: shoulder, elbow (skew axis), forearm slider, and a finger on the wrist mount
    chain:
      - { module: rotary, joint: S, coordinate: shoulder, axis: [0.3, 1, 0.2], link: [0.05, 0.1, -0.02], fixed: S2, connector: [0, 0.02, 0],
          link_body: { mass: m_link, com: [0.02, 0.05, -0.01], inertia: [0.004, 0.003, 0.005, 0.0005, -0.0004, 0.0002] },
          connector_body: { mass: 0.2, com: [0, 0.01, 0] } }
      - { module: rotary, joint: E, coordinate: elbow, axis: [1, 0.2, -0.4], link: [0.25, 0.03, 0],
          link_body: { mass: 0.7, com: [0.12, 0.01, 0.005], inertia: [0.001, 0.006, 0.0065, 0.0002, 0.0001, -0.0003] } }
      - { module: slider, joint: F, coordinate: reach, axis: [1, 0.1, 0], link: [0.04, 0, 0.01], fixed: W,
          link_body: { mass: 0.4, com: [0.02, 0, 0], inertia: [0.0004, 0.0005, 0.0005] } }
      - { module: rotary, joint: K, coordinate: wrist, axis: y, link: [0.06, 0, 0],
          link_body: { mass: 0.3, com: [0.03, 0.004, 0], inertia: [0.0002, 0.0003, 0.0003, 0.00002, 0, 0] } }
      - { module: rotary, joint: Y, coordinate: finger, parent: W, axis: [0, 0.6, 1], link: [0.02, 0.03, 0],
          link_body: { mass: 0.05, com: [0.01, 0.015, 0], inertia: [0.00002, 0.00001, 0.00002] } }
    end: tip
    points:
      - { name: cuff, on: E, offset: [0.1, 0, 0.01] }
    bodies:
      - { name: load, on: K, mass: 0.25, com: [0.05, 0, -0.01], inertia: [0.0001, 0.0002, 0.0002] }
branches:
  - { limb: arm, parent: neck, base: [0.04, w, 0.02], side: right, suffix: _r }
  - { limb: arm, parent: neck, base: [0.04, w, 0.02], side: left, suffix: _l }
end_effector: K_l
interaction_points: [cuff_r, tip_r, cuff_l, head]
contacts:
  - { point: cuff_l, viscous: 0.4, coulomb: 0.2, smooth: 0.01 }
