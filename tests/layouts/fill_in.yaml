# A base rotation about z, then sliders along the rotating x and y axes: the
# sliders do not move each other (M[y][x] is structurally zero) but both couple
# to the base, so eliminating the base coordinate first fills that entry in.
# Exercises the fill-in path of the unrolled solve (modelgen/src/emit/solve.rs),
# which no shipped layout has (tests/tests/dynamics_reference.rs).
name: fill_in
doc: Base rotation with radial and tangential sliders (a structural zero of M that fills in).
convention: serial
parameters:
  m: { doc: "radial slider mass", unit: kg, value: 0.7 }
module_types:
  rotary: { doc: "revolute joint about z", kind: revolute, axis: z }
  radial: { doc: "prismatic joint along x", kind: prismatic, axis: x }
  tangential: { doc: "prismatic joint along y", kind: prismatic, axis: y }
chain:
  - { module: rotary, joint: J1, coordinate: theta, link: [0.3, 0.1, 0],
      link_body: { mass: 1.2, com: [0.1, 0.05, 0], inertia: [0.01, 0.02, 0.03] } }
  - { module: radial, joint: J2, coordinate: x,
      link_body: { mass: m, com: [0.05, 0.02, 0.01], inertia: [0.002, 0.003, 0.004] } }
  - { module: tangential, joint: J3, coordinate: y,
      link_body: { mass: 0.4, com: [0.01, 0.03, 0], inertia: [0.001, 0.001, 0.002] } }
end: E
