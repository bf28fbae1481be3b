# Robot description of the floating-base test chain.
model: floating_chain.xml
root: pelvis
frames:
  right_hand: r_hand
  left_sole: l_sole
  right_sole: r_sole
  torso: torso
