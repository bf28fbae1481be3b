# Robot description of the 7-dof test arm: only four joints are actuated, two have velocity limits.
model: arm7.xml
root: base
frames:
  right_hand: tool_tip
  torso: link1
joint_actuators:
  j1: m1
  j2: m2
  j4: m4
  j6: m6
velocity_limits:
  j1: 2.5
  j4: 1.5
