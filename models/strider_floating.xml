<!-- Strider (wbtune's own humanoid) with a free-floating pelvis on a floor at z = 0, facing +x.
     The free joint is unnamed on purpose (as in much published MJCF): look it up by type. -->
<mujoco model="strider_floating">
  <include file="strider_defaults.xml"/>
  <worldbody>
    <light name="key" pos="1.5 -1 2.5" dir="-0.5 0.3 -1" directional="true"/>
    <geom name="floor" class="environment" type="plane" size="5 5 0.05" material="grid"/>
    <body name="pelvis" childclass="strider" pos="0 0 0.65">
      <freejoint/>
      <include file="strider_body.xml"/>
    </body>
  </worldbody>
  <include file="strider_actuators.xml"/>
  <keyframe>
    <!-- pelvis (x y z, quat), then the joints in the order of strider_fixed.xml. Knees bent; hip
         and ankle pitch keep the pelvis upright, the soles flat and the CoM over the middle of the
         feet; arms as the home pose of strider_fixed.xml. -->
    <key name="stand" qpos="0 0 0.636498 1 0 0 0 0 -0.159749 0.35 -0.190251 0 0 -0.159749 0.35 -0.190251 0 0 0 -0.3 0.1 0 1.3 0 -0.3 -0.1 0 1.3 0 0"/>
  </keyframe>
</mujoco>
