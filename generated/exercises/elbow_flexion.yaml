# Elbow flexion/extension for the 1-DOF elbow layout (elbow.yaml): two slow
# sweeps and a faster oscillation about mid-range.
name: elbow_flexion
doc: Elbow flexion and extension sweeps, then an oscillation.
range_of_motion:
  theta4: [-0.1, 2.2]
poses:
  rest: [0.3]
start: rest
segments:
  - sweep: { coordinate: theta4, to: 1.8, duration: 2.0, repetitions: 2 }
  - sinusoid: { coordinate: theta4, amplitude: 0.25, frequency: 1.0, cycles: 3 }
