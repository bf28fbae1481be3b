<!-- Strider (wbtune's own humanoid) with the pelvis welded to the world at (0, 0, 0.65) m, facing
     world +x: with straight legs the soles are 5 mm above a floor at z = 0. This robot-only model
     is what a controller uses for the reach and obstacle scenes. -->
<mujoco model="strider_fixed">
  <include file="strider_defaults.xml"/>
  <worldbody>
    <light name="key" pos="1.5 -1 2.5" dir="-0.5 0.3 -1" directional="true"/>
    <body name="pelvis" childclass="strider" pos="0 0 0.65">
      <include file="strider_body.xml"/>
    </body>
  </worldbody>
  <include file="strider_actuators.xml"/>
  <keyframe>
    <!-- qpos order: left leg (hip roll, hip pitch, knee, ankle pitch, ankle roll), right leg,
         waist yaw, waist pitch, left arm (shoulder pitch, roll, yaw, elbow, wrist pitch), right
         arm, neck yaw. Legs straight; arms reaching-ready: shoulder pitch -0.3, roll +-0.1 outward,
         elbow 1.3 rad (74 deg), the hands in front of the body. -->
    <key name="home" qpos="0 0 0 0 0 0 0 0 0 0 0 0 -0.3 0.1 0 1.3 0 -0.3 -0.1 0 1.3 0 0"/>
  </keyframe>
</mujoco>
