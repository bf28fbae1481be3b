<!-- Floating-base chain for the model-layer tests: a free root, a ball joint, a slide joint,
     two legs with sole sites and an arm with a hand site. -->
<mujoco model="floating_chain">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.001"/>
  <default>
    <joint damping="0.5" armature="0.02"/>
    <geom type="capsule" size="0.03" density="800"/>
  </default>
  <worldbody>
    <geom name="floor" type="plane" size="5 5 0.1"/>
    <body name="pelvis" pos="0 0 0.8">
      <freejoint name="root"/>
      <geom type="box" size="0.1 0.15 0.05"/>
      <body name="torso" pos="0.0 0 0.1">
        <joint name="waist" type="ball" damping="0.2"/>
        <geom fromto="0 0 0 0 0 0.3"/>
        <body name="r_arm" pos="0 -0.15 0.25" euler="0.2 0 0">
          <joint name="r_shoulder" type="hinge" axis="0 1 0" range="-2 2"/>
          <geom fromto="0 0 0 0.02 0 -0.25"/>
          <body name="r_forearm" pos="0.02 0 -0.25">
            <joint name="r_elbow" type="hinge" axis="0 1 0" range="0 2.5"/>
            <joint name="r_slide" type="slide" axis="0 0 1" range="-0.05 0.05"/>
            <geom fromto="0 0 0 0.2 0 0"/>
            <site name="r_hand" pos="0.22 0 0" euler="0 0.3 0.2"/>
          </body>
        </body>
      </body>
      <body name="r_thigh" pos="0 -0.1 -0.05">
        <joint name="r_hip" type="hinge" axis="0 1 0" range="-1.5 1.5"/>
        <geom fromto="0 0 0 0 0 -0.35"/>
        <body name="r_shank" pos="0 0 -0.35">
          <joint name="r_knee" type="hinge" axis="0 1 0" range="-2.5 0"/>
          <geom fromto="0 0 0 0 0 -0.35"/>
          <body name="r_foot" pos="0 0 -0.35">
            <joint name="r_ankle" type="hinge" axis="1 0 0" range="-0.8 0.8"/>
            <geom type="box" size="0.08 0.04 0.01" pos="0.02 0 -0.03"/>
            <site name="r_sole" pos="0.01 0 -0.04"/>
          </body>
        </body>
      </body>
      <body name="l_thigh" pos="0 0.1 -0.05">
        <joint name="l_hip" type="hinge" axis="0 1 0" range="-1.5 1.5"/>
        <geom fromto="0 0 0 0 0 -0.35"/>
        <body name="l_shank" pos="0 0 -0.35">
          <joint name="l_knee" type="hinge" axis="0 1 0" range="-2.5 0"/>
          <geom fromto="0 0 0 0 0 -0.35"/>
          <body name="l_foot" pos="0 0 -0.35">
            <joint name="l_ankle" type="hinge" axis="1 0 0" range="-0.8 0.8"/>
            <geom type="box" size="0.08 0.04 0.01" pos="0.02 0 -0.03"/>
            <site name="l_sole" pos="0.01 0 -0.04"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor name="r_shoulder_motor" joint="r_shoulder" forcelimited="true" forcerange="-30 30"/>
    <motor name="r_elbow_motor" joint="r_elbow" forcelimited="true" forcerange="-20 20"/>
    <motor name="r_hip_motor" joint="r_hip" forcelimited="true" forcerange="-60 60"/>
    <motor name="r_knee_motor" joint="r_knee" forcelimited="true" forcerange="-60 60"/>
    <motor name="r_ankle_motor" joint="r_ankle" forcelimited="true" forcerange="-40 40"/>
    <motor name="l_hip_motor" joint="l_hip" forcelimited="true" forcerange="-60 60"/>
    <motor name="l_knee_motor" joint="l_knee" forcelimited="true" forcerange="-60 60"/>
    <motor name="l_ankle_motor" joint="l_ankle" forcelimited="true" forcerange="-40 40"/>
  </actuator>
  <keyframe>
    <key name="stand" qpos="0 0 0.86 1 0 0 0  1 0 0 0  0.3 0.6 0  -0.3 -0.5 0.1  -0.3 -0.5 -0.1"/>
  </keyframe>
</mujoco>
