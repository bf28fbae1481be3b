<!-- Reach scenes (push, model error, weak actuator): the floating robot of icub_floating.xml on a
     floor with the heavy-weight scenario's table in front of it and nothing in its hands. The
     controller's model is icub_floating.xml: it does not know the table. qpos/qvel: the robot's
     coordinates only, in the order of icub_floating.xml. -->
<mujoco model="scene_reach">
  <include file="icub_defaults.xml"/>
  <worldbody>
    <light name="key" pos="1.5 -1 2.5" dir="-0.5 0.3 -1" directional="true"/>
    <geom name="floor" class="environment" type="plane" size="5 5 0.05" material="grid"/>
    <body name="root_link" childclass="icub" pos="0 0 0.63" quat="0 0 0 1">
      <freejoint name="root"/>
      <include file="icub_body.xml"/>
    </body>
    <!-- table centred 0.4 m in front of the robot: top 0.44 (x) x 0.64 (y) x 0.02 m, top surface at 0.395 m -->
    <body name="table" pos="0.4 0 0">
      <geom name="table_top" class="environment" type="box" size="0.22 0.32 0.01" pos="0 0 0.385"/>
      <geom class="environment" type="box" size="0.015 0.015 0.1875" pos="0.195 0.295 0.1875"/>
      <geom class="environment" type="box" size="0.015 0.015 0.1875" pos="0.195 -0.295 0.1875"/>
      <geom class="environment" type="box" size="0.015 0.015 0.1875" pos="-0.195 0.295 0.1875"/>
      <geom class="environment" type="box" size="0.015 0.015 0.1875" pos="-0.195 -0.295 0.1875"/>
    </body>
  </worldbody>
  <include file="icub_contact.xml"/>
  <include file="icub_actuators.xml"/>
  <keyframe>
    <!-- identical to keyframe stand of icub_floating.xml -->
    <key name="stand" qpos="0 0 0.61225 0 0 0 1 0.130151 0 0 -0.35 -0.219849 0 0 0 0 0 0 0 -0.436332 0.349066 0 0.872665 0 0 0 -0.436332 0.349066 0 0.872665 0 0 0 0.130151 0 0 -0.35 -0.219849 0"/>
  </keyframe>
</mujoco>
