# Robot description of Strider, wbtune's own humanoid (models/README.md, "Strider"), floating base.
model: strider_floating.xml   # relative to this YAML file
base: floating
root: pelvis
frames:                     # bodies or sites of the model
  left_hand: left_palm
  right_hand: right_palm
  left_sole: left_foot_sole
  right_sole: right_foot_sole
  torso: upper_body
  pelvis: pelvis
# Each sole's contact polygon in its sole frame (m, z = 0): a hexagon with a chamfered toe,
# 0.12 x 0.06 m inside the 0.20 x 0.10 m foot box's bottom face (a margin as the reference
# implementation's iCub points keep; with points within 3 cm of the toe, the balance-and-reach
# scenario topples at 0.85 s, see models/README.md).
contacts:
  left_sole: [[-0.06, -0.03, 0], [0.04, -0.03, 0], [0.06, -0.01, 0], [0.06, 0.01, 0], [0.04, 0.03, 0], [-0.06, 0.03, 0]]
  right_sole: [[-0.06, -0.03, 0], [0.04, -0.03, 0], [0.06, -0.01, 0], [0.06, 0.01, 0], [0.04, 0.03, 0], [-0.06, 0.03, 0]]
keyframe: stand
collisions: as_model        # robot geoms collide only with the environment (strider_defaults.xml)
