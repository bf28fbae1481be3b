<!-- Test robot for the reduced QP formulation (tests/control/test_formulation.cpp): a
     floating pelvis on a left leg of 5 hinges (no hip yaw: its sole cannot be eliminated by
     the 6 sole rows) and a right leg of 7 (a shin twist on top of the usual 6: 6 of 7 are
     eliminated), a one-joint torso and a 3-joint right arm ending in site r_hand. The sole
     sites are named l_sole / r_sole, so a bare load finds them as the sole frames. -->
<mujoco model="legs_5_7">
  <compiler angle="radian"/>
  <option timestep="0.001"><flag contact="disable"/></option>
  <default>
    <joint limited="true" range="-2 2" damping="0.5" armature="0.01"/>
    <geom type="capsule" size="0.03" density="1000"/>
    <motor ctrllimited="true" ctrlrange="-150 150"/>
  </default>
  <worldbody>
    <body name="pelvis" pos="0 0 0.62">
      <freejoint name="root"/>
      <geom type="box" size="0.06 0.12 0.05" mass="4"/>
      <body name="l_thigh" pos="0 0.1 -0.05">
        <joint name="l_hip_roll" axis="1 0 0"/>
        <joint name="l_hip_pitch" axis="0 1 0"/>
        <geom fromto="0 0 0 0 0 -0.25" mass="1.5"/>
        <body name="l_shin" pos="0 0 -0.25">
          <joint name="l_knee" axis="0 1 0"/>
          <geom fromto="0 0 0 0 0 -0.25" mass="1"/>
          <body name="l_foot" pos="0 0 -0.25">
            <joint name="l_ankle_pitch" axis="0 1 0"/>
            <joint name="l_ankle_roll" axis="1 0 0"/>
            <geom type="box" pos="0.02 0 -0.02" size="0.06 0.03 0.01" mass="0.4"/>
            <site name="l_sole" pos="0 0 -0.03"/>
          </body>
        </body>
      </body>
      <body name="r_thigh" pos="0 -0.1 -0.05">
        <joint name="r_hip_yaw" axis="0 0 1"/>
        <joint name="r_hip_roll" axis="1 0 0"/>
        <joint name="r_hip_pitch" axis="0 1 0"/>
        <geom fromto="0 0 0 0 0 -0.25" mass="1.5"/>
        <body name="r_shin" pos="0 0 -0.25">
          <joint name="r_knee" axis="0 1 0"/>
          <joint name="r_shin_twist" axis="0 0 1"/>
          <geom fromto="0 0 0 0 0 -0.25" mass="1"/>
          <body name="r_foot" pos="0 0 -0.25">
            <joint name="r_ankle_pitch" axis="0 1 0"/>
            <joint name="r_ankle_roll" axis="1 0 0"/>
            <geom type="box" pos="0.02 0 -0.02" size="0.06 0.03 0.01" mass="0.4"/>
            <site name="r_sole" pos="0 0 -0.03"/>
          </body>
        </body>
      </body>
      <body name="torso" pos="0 0 0.05">
        <joint name="torso_pitch" axis="0 1 0"/>
        <geom fromto="0 0 0 0 0 0.3" size="0.05" mass="3"/>
        <body name="r_upper_arm" pos="0 -0.15 0.28">
          <joint name="r_shoulder_pitch" axis="0 1 0"/>
          <joint name="r_shoulder_roll" axis="1 0 0"/>
          <geom fromto="0 0 0 0 0 -0.2" size="0.02" mass="0.5"/>
          <body name="r_forearm" pos="0 0 -0.2">
            <joint name="r_elbow" axis="0 1 0"/>
            <geom fromto="0 0 0 0.2 0 0" size="0.02" mass="0.3"/>
            <site name="r_hand" pos="0.2 0 0"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor joint="l_hip_roll"/> <motor joint="l_hip_pitch"/> <motor joint="l_knee"/>
    <motor joint="l_ankle_pitch"/> <motor joint="l_ankle_roll"/>
    <motor joint="r_hip_yaw"/> <motor joint="r_hip_roll"/> <motor joint="r_hip_pitch"/> <motor joint="r_knee"/>
    <motor joint="r_shin_twist"/> <motor joint="r_ankle_pitch"/> <motor joint="r_ankle_roll"/>
    <motor joint="torso_pitch"/> <motor joint="r_shoulder_pitch"/> <motor joint="r_shoulder_roll"/> <motor joint="r_elbow"/>
  </actuator>
  <keyframe>
    <!-- knees bent: root (7), left leg (5), right leg (7), torso, arm (3) -->
    <key name="stand" qpos="0 0 0.6 1 0 0 0  0 -0.3 0.6 -0.3 0  0 0 -0.3 0.6 0 -0.3 0  0  0.2 0 -0.5"/>
  </keyframe>
</mujoco>
