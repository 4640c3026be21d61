# A pick-and-place motion for the paper's SCARA (scara.yaml) holding its
# grasped object (the layout's `grasp:`): lift the quill and back, swing the
# arm out to the place pose and back, turn the tool, and fast vertical
# strokes of the quill that make the object's friction work hardest. Coordinates theta1,
# theta2, theta4 in radians, the quill P in metres.
name: scara_pick_place
doc: Lift, carry across and back, turn the tool, and fast quill strokes.
sample_rate: 100
control_rate: 1000
range_of_motion:
  theta1: [-1.6, 1.6]
  theta2: [-2.0, 2.0]
  P: [-0.15, 0.15]
  theta4: [-3.2, 3.2]
poses:
  rest: [0, 0.6, 0, 0]
  place: [1.2, -0.6, 0.05, 1.5]
start: rest
segments:
  - sweep: { coordinate: P, to: 0.08, duration: 0.8, repetitions: 1 }
  - reach: { to: place, duration: 1.2, repetitions: 1 }
  - sweep: { coordinate: theta4, to: 2.5, duration: 1.0, repetitions: 1 }
  - sweep: { coordinate: P, to: 0.12, duration: 0.25, repetitions: 2 }
  - hold: { duration: 0.3 }
