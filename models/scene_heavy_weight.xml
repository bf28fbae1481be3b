<!-- Heavy-weight scenario: the floating robot of icub_floating.xml on a floor, a table in front
     of it and a 1 kg cube welded to the right hand. The controller's model is icub_floating.xml:
     it knows neither the table nor the cube. qpos/qvel: the robot's coordinates come first,
     in the same order as in icub_floating.xml, then the cube's free joint (7 qpos, 6 qvel). -->
<mujoco model="scene_heavy_weight">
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
    <!-- 1 kg cube, 0.08 m edge, held with one face on the palm (site r_hand). Its body pose is the
         held pose at keyframe stand; start simulations from that keyframe. -->
    <body name="payload" pos="0.299552 -0.117511 0.595501" quat="0.636200 -0.762324 0.117800 0.015329">
      <freejoint name="payload"/>
      <inertial pos="0 0 0" mass="1" diaginertia="1.0667e-3 1.0667e-3 1.0667e-3"/>
      <geom name="payload_box" class="payload" type="box" size="0.04 0.04 0.04"/>
    </body>
  </worldbody>
  <include file="icub_contact.xml"/>
  <include file="icub_actuators.xml"/>
  <equality>
    <!-- relpose = pose of r_hand in the cube frame: cube centre 0.04 m along the palm normal of
         site r_hand, cube axes = palm axes. solref 5 ms (default 20 ms) so the soft weld sags
         about 0.06 mm under the cube's weight instead of 0.6 mm. -->
    <weld name="payload_in_hand" body1="payload" body2="r_hand"
          relpose="-0.059234 -0.001695 -0.045557 0.092296 -0.092296 0.701057 -0.701058"
          solref="0.005 1"/>
  </equality>
  <keyframe>
    <!-- robot part identical to keyframe stand of icub_floating.xml, then the cube in the hand -->
    <key name="stand" qpos="0 0 0.61225 0 0 0 1 0.130151 0 0 -0.35 -0.219849 0 0 0 0 0 0 0 -0.436332 0.349066 0 0.872665 0 0 0 -0.436332 0.349066 0 0.872665 0 0 0 0.130151 0 0 -0.35 -0.219849 0 0.299552 -0.117511 0.595501 0.636200 -0.762324 0.117800 0.015329"/>
  </keyframe>
</mujoco>
