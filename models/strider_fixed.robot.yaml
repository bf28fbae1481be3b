# Robot description of Strider, wbtune's own humanoid (models/README.md, "Strider"), fixed base.
model: strider_fixed.xml   # relative to this YAML file
base: fixed
root: pelvis
frames:                     # bodies or sites of the model
  left_hand: left_palm
  right_hand: right_palm
  left_sole: left_foot_sole
  right_sole: right_foot_sole
  torso: upper_body
  pelvis: pelvis
# Each sole's contact polygon in its sole frame (m, z = 0): a hexagon inside the 0.20 x 0.10 m
# foot box's bottom face (5 mm in from the heel and the sides), the toe chamfered.
contacts:
  left_sole: [[-0.095, -0.045, 0], [0.060, -0.045, 0], [0.095, -0.015, 0], [0.095, 0.015, 0], [0.060, 0.045, 0], [-0.095, 0.045, 0]]
  right_sole: [[-0.095, -0.045, 0], [0.060, -0.045, 0], [0.095, -0.015, 0], [0.095, 0.015, 0], [0.060, 0.045, 0], [-0.095, 0.045, 0]]
keyframe: home
collisions: as_model        # robot geoms collide only with the environment (strider_defaults.xml)
