# Robot description of the tiny URDF (a URDF has no actuators: none are mapped).
model: tiny.urdf
root: base
frames:
  right_hand: tool
velocity_limits:
  shoulder: 2.0
  elbow: 3.0
