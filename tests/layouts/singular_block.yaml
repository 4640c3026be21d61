# A slider along z carrying a turntable about z whose only mass is a point on
# its axis: the turntable's coordinate has no inertia at all (M's row and
# column for it are zero), so a mask that leaves its torque given has a
# singular free block. Tests that the emitted hybrid_dynamics and a named
# mask return Err(SingularMassMatrix), never NaN (tests/tests/hybrid_named.rs).
name: singular_block
doc: A slider carrying a massless-in-rotation turntable (a singular free block of M).
convention: serial
module_types:
  slider: { doc: "prismatic joint along z", kind: prismatic, axis: z }
  turntable: { doc: "revolute joint about z", kind: revolute, axis: z }
chain:
  - { module: slider, joint: J1, coordinate: z, link_body: { mass: 1.0, com: [0.1, 0, 0], inertia: [0.01, 0.01, 0.01] } }
  - { module: turntable, joint: J2, coordinate: phi, link_body: { mass: 0.5, com: [0, 0, 0.05] } }
end: E
hybrid:
  - { name: free_turntable, torque_joints: [phi] }
  - { name: free_slider, torque_joints: [z] }
