<!-- iCub V2.5 with root_link welded to the world (no root joint), facing world +x.
     This robot-only model is what a controller uses for the obstacle scenario. -->
<mujoco model="icub_fixed">
  <include file="icub_defaults.xml"/>
  <worldbody>
    <light name="key" pos="1.5 -1 2.5" dir="-0.5 0.3 -1" directional="true"/>
    <!-- root_link x points backward: rotating it 180 deg about z makes the robot face +x -->
    <body name="root_link" childclass="icub" pos="0 0 0.65" quat="0 0 0 1">
      <include file="icub_body.xml"/>
    </body>
  </worldbody>
  <include file="icub_contact.xml"/>
  <include file="icub_actuators.xml"/>
  <keyframe>
    <!-- joint order = qpos order: right leg, torso, neck, right arm, left arm, left leg.
         Arms as the paper's home pose: shoulder pitch -25 deg, roll 20 deg, elbow 50 deg. -->
    <key name="home" qpos="0 0 0 0 0 0 0 0 0 0 0 0 -0.436332 0.349066 0 0.872665 0 0 0 -0.436332 0.349066 0 0.872665 0 0 0 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
