<!-- Strider reach scene: the fixed-base robot of strider_fixed.xml (keyframe home), a floor and a
     table in front of it that the controller's model does not know. qpos/qvel: the robot's only,
     in the order of strider_fixed.xml. -->
<mujoco model="scene_strider_reach">
  <include file="strider_fixed.xml"/>
  <worldbody>
    <geom name="floor" class="environment" type="plane" size="5 5 0.05" material="grid"/>
    <!-- table centred 0.5 m in front of the pelvis: top 0.40 (x) x 0.60 (y) x 0.02 m, top surface
         at 0.60 m, front edge at x = 0.30 (the home palms are 0.20 m above it, 0.29 m ahead of the pelvis) -->
    <body name="table" pos="0.5 0 0">
      <geom name="table_top" class="environment" type="box" size="0.2 0.3 0.01" pos="0 0 0.59"/>
      <geom class="environment" type="box" size="0.015 0.015 0.29" pos="0.175 0.275 0.29"/>
      <geom class="environment" type="box" size="0.015 0.015 0.29" pos="0.175 -0.275 0.29"/>
      <geom class="environment" type="box" size="0.015 0.015 0.29" pos="-0.175 0.275 0.29"/>
      <geom class="environment" type="box" size="0.015 0.015 0.29" pos="-0.175 -0.275 0.29"/>
    </body>
  </worldbody>
</mujoco>
