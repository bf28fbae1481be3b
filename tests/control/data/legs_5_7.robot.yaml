# Robot description of the 5- and 7-joint-leg test robot (legs_5_7.xml).
model: legs_5_7.xml
base: floating
frames:
  left_sole: l_sole
  right_sole: r_sole
  right_hand: r_hand
