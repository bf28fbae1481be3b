<!-- iCub V2.5 with a free-floating root on a floor, facing world +x. -->
<mujoco model="icub_floating">
  <include file="icub_defaults.xml"/>
  <worldbody>
    <light name="key" pos="1.5 -1 2.5" dir="-0.5 0.3 -1" directional="true"/>
    <geom name="floor" class="environment" type="plane" size="5 5 0.05" material="grid"/>
    <body name="root_link" childclass="icub" pos="0 0 0.63" quat="0 0 0 1">
      <freejoint name="root"/>
      <include file="icub_body.xml"/>
    </body>
  </worldbody>
  <include file="icub_contact.xml"/>
  <include file="icub_actuators.xml"/>
  <keyframe>
    <!-- root (x y z, quat facing +x), then right leg, torso, neck, right arm, left arm, left leg.
         Knees bent 20 deg; hip and ankle pitch keep the pelvis upright, the soles flat and the CoM
         above the centre of the sole boxes. Arms as the home pose of icub_fixed.xml. -->
    <key name="stand" qpos="0 0 0.61225 0 0 0 1 0.130151 0 0 -0.35 -0.219849 0 0 0 0 0 0 0 -0.436332 0.349066 0 0.872665 0 0 0 -0.436332 0.349066 0 0.872665 0 0 0 0.130151 0 0 -0.35 -0.219849 0"/>
  </keyframe>
</mujoco>
