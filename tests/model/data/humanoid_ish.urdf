<?xml version="1.0"?>
<!-- A small floating humanoid-like tree for the URDF import tests (tests/model/test_urdf_import.cpp):
     pelvis, torso, right arm ending in a fixed hand frame, right leg ending in a fixed sole frame.
     torso_pitch carries a simulator placeholder effort (50000), as iCub's URDF does. The knee
     folds far enough (-3 rad) for the shank to reach into the pelvis box: a self-overlap posture. -->
<robot name="humanoid_ish">
  <link name="pelvis">
    <inertial><origin xyz="0 0 0"/><mass value="5.0"/><inertia ixx="0.05" ixy="0" ixz="0" iyy="0.04" iyz="0" izz="0.05"/></inertial>
    <collision><geometry><box size="0.2 0.3 0.2"/></geometry></collision>
  </link>
  <link name="torso">
    <inertial><origin xyz="0 0 0.15"/><mass value="8.0"/><inertia ixx="0.07" ixy="0" ixz="0" iyy="0.07" iyz="0" izz="0.03"/></inertial>
    <visual><origin xyz="0 0 0.4"/><geometry><sphere radius="0.09"/></geometry></visual>
    <collision><origin xyz="0 0 0.15"/><geometry><cylinder radius="0.08" length="0.3"/></geometry></collision>
  </link>
  <link name="r_upper_arm">
    <inertial><origin xyz="0 0 -0.1"/><mass value="1.0"/><inertia ixx="0.004" ixy="0" ixz="0" iyy="0.004" iyz="0" izz="0.0005"/></inertial>
    <collision><origin xyz="0 0 -0.1"/><geometry><cylinder radius="0.03" length="0.2"/></geometry></collision>
  </link>
  <link name="r_forearm">
    <inertial><origin xyz="0 0 -0.09"/><mass value="0.6"/><inertia ixx="0.002" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.0003"/></inertial>
    <collision><origin xyz="0 0 -0.09"/><geometry><box size="0.04 0.04 0.18"/></geometry></collision>
  </link>
  <link name="r_hand"/>
  <link name="r_thigh">
    <inertial><origin xyz="0 0 -0.15"/><mass value="3.0"/><inertia ixx="0.025" ixy="0" ixz="0" iyy="0.025" iyz="0" izz="0.004"/></inertial>
    <collision><origin xyz="0 0 -0.15"/><geometry><cylinder radius="0.05" length="0.3"/></geometry></collision>
  </link>
  <link name="r_shank">
    <inertial><origin xyz="0 0 -0.15"/><mass value="2.0"/><inertia ixx="0.016" ixy="0" ixz="0" iyy="0.016" iyz="0" izz="0.002"/></inertial>
    <collision><origin xyz="0 0 -0.15"/><geometry><cylinder radius="0.04" length="0.3"/></geometry></collision>
  </link>
  <link name="r_sole"/>

  <joint name="torso_pitch" type="revolute">
    <parent link="pelvis"/><child link="torso"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-1.0" upper="1.0" effort="50000" velocity="50000"/>
  </joint>
  <joint name="r_shoulder_pitch" type="revolute">
    <parent link="torso"/><child link="r_upper_arm"/>
    <origin xyz="0 -0.15 0.28" rpy="0.2 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2.0" upper="2.0" effort="30" velocity="5"/>
  </joint>
  <joint name="r_elbow" type="revolute">
    <parent link="r_upper_arm"/><child link="r_forearm"/>
    <origin xyz="0 0 -0.2" rpy="0 0.3 0"/><axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="0.1" effort="20" velocity="5"/>
    <dynamics damping="0.5"/>
  </joint>
  <joint name="r_hand_fixed" type="fixed">
    <parent link="r_forearm"/><child link="r_hand"/>
    <origin xyz="0.02 0 -0.2" rpy="0 0 0.5"/>
  </joint>
  <joint name="r_hip_pitch" type="revolute">
    <parent link="pelvis"/><child link="r_thigh"/>
    <origin xyz="0 -0.1 -0.05" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="60" velocity="5"/>
  </joint>
  <joint name="r_knee" type="revolute">
    <parent link="r_thigh"/><child link="r_shank"/>
    <origin xyz="0 0 -0.3" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-3.0" upper="0.1" effort="40" velocity="5"/>
  </joint>
  <joint name="r_sole_fixed" type="fixed">
    <parent link="r_shank"/><child link="r_sole"/>
    <origin xyz="0.03 0 -0.32" rpy="0.1 -0.2 0"/>
  </joint>
</robot>
