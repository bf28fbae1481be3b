# Robot description of the fixed-base iCub V2.5 (icub_fixed.xml): what wbtune's controller
# needs to know about the model. Every key: scenarios/README.md, "Robot descriptions".
model: icub_fixed.xml
base: fixed                # root_link welded to the world at (0, 0, 0.65) m, facing +x
root: root_link
frames:
  left_hand: l_hand        # the URDF's l_hand_dh_frame / r_hand_dh_frame palm frames (sites)
  right_hand: r_hand
  left_sole: l_sole
  right_sole: r_sole
  torso: torso             # site on the chest, on the torso-yaw axis
  pelvis: root_link
keyframe: home             # arms in the paper's home pose
