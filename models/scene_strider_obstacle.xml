<!-- Strider obstacle scene: the fixed-base robot of strider_fixed.xml (keyframe home), a floor and
     a thin plate it does not know about. The plate is the mocap body "obstacle" (geom
     "obstacle_plate"): a scenario moves it by writing mjData.mocap_pos/mocap_quat. It starts
     parked 5 m to the robot's left, out of reach. qpos/qvel: the robot's only. -->
<mujoco model="scene_strider_obstacle">
  <include file="strider_fixed.xml"/>
  <worldbody>
    <geom name="floor" class="environment" type="plane" size="5 5 0.05" material="grid"/>
    <body name="obstacle" mocap="true" pos="0 5 1">
      <!-- 0.20 m along x (forward), 0.60 m across, 0.01 m thick -->
      <geom name="obstacle_plate" class="environment" type="box" size="0.1 0.3 0.005" rgba="0.95 0.8 0.1 1"/>
    </body>
  </worldbody>
</mujoco>
