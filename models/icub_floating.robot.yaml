# Robot description of the free-floating iCub V2.5 (icub_floating.xml), standing on its soles.
# Every key: scenarios/README.md, "Robot descriptions".
model: icub_floating.xml
base: floating             # free joint `root` on root_link
root: root_link
frames:
  left_hand: l_hand
  right_hand: r_hand
  left_sole: l_sole        # URDF sole frames: x forward, y left, z up, on the bottom of the sole boxes
  right_sole: r_sole
  torso: torso
  pelvis: root_link
contacts:                  # the reference implementation's four points per sole (m, sole frame)
  left_sole: [[-0.02, 0.02, 0], [-0.02, -0.02, 0], [0.06, 0.02, 0], [0.06, -0.02, 0]]
  right_sole: [[-0.02, 0.02, 0], [-0.02, -0.02, 0], [0.06, 0.02, 0], [0.06, -0.02, 0]]
keyframe: stand            # knees bent 20 degrees, CoM over the middle of the soles
