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
module_types:
  pin_motor: { doc: "motor, revolute joint, link and connector", kind: revolute }
origin: G0
chain:
  - { module: pin_motor, joint: G, coordinate: theta4, axis: -y, link: [l8, 0, 0], fixed: H, connector: [l9, 0, 0] }
end: M
points:
  - { name: forearm_cuff, on: H, offset: [0, 0, 0.03] }
