<!-- Fixed-base 7-dof arm for the model-layer tests: mixed joint axes, limits, springs,
     damping, armature, a fixed tendon, a dof-less body and offset sites. -->
<mujoco model="arm7">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.001" gravity="0 0 -9.81"/>
  <default>
    <joint damping="0.3" armature="0.01"/>
    <geom type="capsule" size="0.03" density="1000"/>
  </default>
  <worldbody>
    <body name="base" pos="0 0 0.5">
      <geom type="box" size="0.08 0.08 0.04"/>
      <body name="link1" pos="0 0 0.06">
        <joint name="j1" type="hinge" axis="0 0 1" range="-2.5 2.5" stiffness="2" springref="0.2"/>
        <geom fromto="0 0 0 0 0 0.2"/>
        <body name="link2" pos="0 0 0.2" quat="0.9238795 0 0.3826834 0">
          <joint name="j2" type="hinge" axis="0 1 0" range="-1.8 1.8"/>
          <geom fromto="0 0 0 0.25 0 0"/>
          <body name="link3" pos="0.25 0 0">
            <joint name="j3" type="hinge" axis="1 0 0" range="-2.8 2.8"/>
            <geom fromto="0 0 0 0.2 0.02 0"/>
            <body name="link4" pos="0.2 0.02 0" euler="0.3 -0.2 0.5">
              <joint name="j4" type="hinge" axis="0 1 0" range="-2 0.5"/>
              <geom fromto="0 0 0 0.18 0 0"/>
              <body name="link5" pos="0.18 0 0">
                <joint name="j5" type="hinge" axis="0.6 0 0.8"/>
                <geom fromto="0 0 0 0.1 0 0.03"/>
                <body name="link6" pos="0.1 0 0.03">
                  <joint name="j6" type="hinge" axis="0 0 1" range="-1.5 1.5" damping="0.1"/>
                  <geom fromto="0 0 0 0.06 0 0"/>
                  <body name="link7" pos="0.06 0 0">
                    <joint name="j7" type="hinge" axis="1 0 0" range="-3 3"/>
                    <geom type="box" size="0.03 0.04 0.01" pos="0.03 0 0"/>
                    <body name="tool" pos="0.07 0.01 -0.02" euler="0.4 0.1 -0.3">
                      <geom type="sphere" size="0.02"/>
                      <site name="tool_tip" pos="0.05 0 0.01" euler="0 0.5 0"/>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <tendon>
    <fixed name="coupling" stiffness="1.5" damping="0.2" springlength="0.1">
      <joint joint="j2" coef="1"/>
      <joint joint="j4" coef="-0.5"/>
    </fixed>
  </tendon>
  <actuator>
    <motor name="m1" joint="j1" gear="2" forcelimited="true" forcerange="-20 30"/>
    <motor name="m2" joint="j2" ctrllimited="true" ctrlrange="-1 1" gear="40"/>
    <motor name="m3" joint="j3" forcelimited="true" forcerange="-15 15"/>
    <motor name="m4" joint="j4" forcelimited="true" forcerange="-15 15"/>
    <motor name="m5" joint="j5"/>
    <motor name="m6" joint="j6" gear="-3" forcelimited="true" forcerange="-1 2"/>
    <motor name="m7" joint="j7" forcelimited="true" forcerange="-5 5"/>
  </actuator>
  <keyframe>
    <key name="home" qpos="0.1 0.3 -0.2 -1.0 0.4 0.2 -0.1"/>
  </keyframe>
</mujoco>
