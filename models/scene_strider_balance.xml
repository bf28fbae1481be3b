<!-- Strider balance scene: the floating robot of strider_floating.xml (floor, keyframe stand)
     with a table in front of it that the controller's model does not know. qpos/qvel: the
     robot's only, in the order of strider_floating.xml (7 + 23 qpos, 6 + 23 qvel). -->
<mujoco model="scene_strider_balance">
  <include file="strider_floating.xml"/>
  <worldbody>
    <!-- table centred 0.5 m in front of the pelvis: top 0.40 (x) x 0.60 (y) x 0.02 m, top surface
         at 0.60 m, front edge at x = 0.30 -->
    <body name="table" pos="0.5 0 0">
      <geom name="table_top" class="environment" type="box" size="0.2 0.3 0.01" pos="0 0 0.59"/>
      <geom class="environment" type="box" size="0.015 0.015 0.29" pos="0.175 0.275 0.29"/>
      <geom class="environment" type="box" size="0.015 0.015 0.29" pos="0.175 -0.275 0.29"/>
      <geom class="environment" type="box" size="0.015 0.015 0.29" pos="-0.175 0.275 0.29"/>
      <geom class="environment" type="box" size="0.015 0.015 0.29" pos="-0.175 -0.275 0.29"/>
    </body>
  </worldbody>
</mujoco>
