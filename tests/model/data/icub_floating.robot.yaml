# Example robot description of the project's floating-base iCub (models/icub_floating.xml).
model: ../../../models/icub_floating.xml
root: root_link
frames:
  left_hand: l_hand
  right_hand: r_hand
  left_sole: l_sole
  right_sole: r_sole
  torso: torso
