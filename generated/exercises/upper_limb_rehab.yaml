# A session for the paper's upper-limb robot (upper_limb.yaml): range-of-motion
# sweeps of the shoulder, elbow and wrist, a minimum-jerk reach and back, and a
# slow wrist oscillation. Angles in radians, in the layout's coordinates
# theta1..theta7; the ranges below are conservative fractions of typical
# active ranges of motion, to stay inside a patient's comfortable range.
name: upper_limb_rehab
doc: Shoulder, elbow and wrist range-of-motion sweeps, a reach, and a wrist oscillation.
sample_rate: 100
control_rate: 1000
range_of_motion:
  theta1: [-0.8, 0.8]
  theta2: [-0.8, 0.8]
  theta3: [-0.4, 1.6]
  theta4: [-0.1, 2.0]
  theta5: [-0.9, 0.9]
  theta6: [-0.6, 0.6]
  theta7: [-1.0, 1.0]
poses:
  rest:  [0, 0, 0.3, 0.5, 0, 0, 0]
  reach: [0.3, 0.2, 0.9, 1.2, 0.2, 0.1, 0.3]
start: rest
segments:
  - sweep: { coordinate: theta3, to: 1.3, duration: 2.0, repetitions: 1 }
  - sweep: { coordinate: theta4, to: 1.6, duration: 1.5, repetitions: 2 }
  - reach: { to: reach, duration: 2.0, repetitions: 1 }
  - sinusoid: { coordinate: theta7, amplitude: 0.6, frequency: 0.5, cycles: 2 }
  - hold: { duration: 0.5 }
patient_force: { point: T, force: [0, 0, -5] }
