<!-- Obstacle-avoidance scenario: the fixed-base robot (icub_fixed.xml, keyframe home) and a thin
     plate it does not know about. The plate is a mocap body: a simulation moves it by writing
     mjData.mocap_pos/mocap_quat. It starts parked 5 m to the robot's left, out of reach. -->
<mujoco model="scene_obstacle">
  <include file="icub_fixed.xml"/>
  <worldbody>
    <geom name="floor" class="environment" type="plane" size="5 5 0.05" material="grid"/>
    <body name="obstacle" mocap="true" pos="0 5 1">
      <!-- 0.20 m along x (forward), 0.60 m across, 0.01 m thick -->
      <geom name="obstacle_plate" class="environment" type="box" size="0.1 0.3 0.005" rgba="0.95 0.8 0.1 1"/>
    </body>
  </worldbody>
</mujoco>
