<!-- Self-collision exclusions beyond MuJoCo's automatic parent/child filter: the upper arm
     (trunk bit) overlaps the forearm (arm bit) at the elbow. -->
<mujoco>
  <contact>
    <exclude body1="r_shoulder_3" body2="r_forearm"/>
    <exclude body1="l_shoulder_3" body2="l_forearm"/>
  </contact>
</mujoco>
