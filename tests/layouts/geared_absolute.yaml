# The same arm as geared.yaml in the absolute convention (generated from it by sed; keep them in step).
# A geared 4-DOF arm: every actuated joint is driven through a gearbox, as the
# pin-motor modules of the paper's robot are. A vertical base axis (its
# rotor's reflected inertia cannot be told from the first link's Izz: the base
# parameters lump them), a shoulder about y, a prismatic slide on a ball screw
# (gear ratio in rad/m) and a wrist about x whose motor has no friction of its
# own. Joint-side friction on two joints as well. Two size presets, so that
# rotor inertias and ratios vary by size. Used by tests/tests/motors.rs.
name: geared_absolute
doc: A geared RRPR arm with motors (rotor inertia, gear ratio, motor-side friction).
convention: absolute
sizes: { small: "a small module set", large: "a large module set" }
default_size: large
parameters:
  l1: { doc: "upper link length", unit: m, small: 0.2, large: 0.3 }
  m1: { doc: "first link mass", unit: kg, small: 1.1, large: 1.8 }
  i_m: { doc: "rotor inertia of the large motors", unit: kg*m^2, small: 0.000012, large: 0.000033 }
  k: { doc: "gear ratio of the large motors", small: 50, large: 100 }
  b_m: { doc: "motor-side viscous friction", unit: N*m*s/rad, small: 0.00002, large: 0.00004 }
  f_m: { doc: "motor-side Coulomb friction", unit: N*m, small: 0.001, large: 0.002 }
module_types:
  base: { doc: "revolute about z", kind: revolute, axis: z,
          motor: { rotor_inertia: i_m, gear_ratio: k, friction: { viscous: b_m, coulomb: f_m, smooth: 5 } } }
  pitch: { doc: "revolute about y", kind: revolute, axis: y }
  screw: { doc: "prismatic along x", kind: prismatic, axis: x }
  roll: { doc: "revolute about x", kind: revolute, axis: x }
chain:
  - { module: base, joint: A, coordinate: q1, link: [0, 0, 0.1],
      link_body: { mass: 2.0, com: [0.01, 0.0, 0.05], inertia: [0.004, 0.005, 0.003] } }
  - { module: pitch, joint: B, coordinate: q2, link: [l1, 0, 0],
      friction: { viscous: 0.05, coulomb: 0.2, smooth: 0.1 },
      motor: { rotor_inertia: i_m, gear_ratio: "1.2*k", friction: { viscous: b_m, coulomb: f_m } },
      link_body: { mass: m1, com: ["l1/2", 0.01, 0], inertia: [0.001, "m1*l1*l1/12", "m1*l1*l1/12"] } }
  - { module: screw, joint: C, coordinate: x3,
      motor: { rotor_inertia: 0.000002, gear_ratio: 1256.6, friction: { viscous: 0.000001, coulomb: 0.0005, smooth: 20 } },
      link_body: { mass: 0.6, com: [0.05, 0, 0.01], inertia: [0.0004, 0.0006, 0.0005] } }
  - { module: roll, joint: D, coordinate: q4, link: [0.05, 0, 0],
      friction: { viscous: 0.01 },
      motor: { rotor_inertia: 0.000005, gear_ratio: 30 },
      link_body: { mass: 0.3, com: [0.02, 0.01, 0], inertia: [0.0002, 0.0003, 0.00025, 0.00001, 0, 0] } }
end: E
