<!-- Obstacle-course scenario: the fixed-base robot (icub_fixed.xml, keyframe home) and two thin
     plates it does not know about, placed by the scenario at staggered heights with their gaps
     on opposite sides, so that a hand moving straight up must weave out, up, in and up again.
     Both are mocap bodies parked out of reach until the scenario places them. -->
<mujoco model="scene_obstacle_course">
  <include file="icub_fixed.xml"/>
  <worldbody>
    <geom name="floor" class="environment" type="plane" size="5 5 0.05" material="grid"/>
    <body name="plate_low" mocap="true" pos="0 5 1">
      <!-- 0.20 m along x (forward), 0.38 m across, 0.01 m thick -->
      <geom name="plate_low_geom" class="environment" type="box" size="0.1 0.19 0.005" rgba="0.95 0.8 0.1 1"/>
    </body>
    <body name="plate_high" mocap="true" pos="0 6 1">
      <!-- 0.20 m along x (forward), 0.36 m across, 0.01 m thick -->
      <geom name="plate_high_geom" class="environment" type="box" size="0.1 0.18 0.005" rgba="0.9 0.45 0.1 1"/>
    </body>
  </worldbody>
</mujoco>
