<!-- Compiler, physics options, default classes and materials of Strider, wbtune's own humanoid
     (the project's design, not a model of an existing robot). Included at the top level of every
     Strider model; see README.md, "Strider: a second humanoid, not iCub". -->
<mujoco>
  <compiler angle="radian" inertiafromgeom="false"/>
  <option timestep="0.001" integrator="Euler"/>
  <!-- room for a fallen robot's contacts without overflowing the constraint buffers -->
  <size njmax="1000" nconmax="200"/>
  <visual>
    <global offwidth="1280" offheight="960"/>
  </visual>

  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.25 0.28 0.32" rgb2="0.35 0.38 0.42"
             width="512" height="512"/>
    <material name="grid" texture="grid" texrepeat="8 8" reflectance="0.1"/>
  </asset>

  <default>
    <!-- Collision bits: robot geoms have contype 2, conaffinity 1; environment geoms contype 3,
         conaffinity 3. A pair collides when one's contype meets the other's conaffinity, so
         robot-robot pairs never collide (2 & 1 = 0: no self-collision in any posture), robot-
         environment pairs do (2 & 3), and environment geoms (e.g. a free object) collide with each
         other (3 & 3). -->
    <default class="environment">
      <geom contype="3" conaffinity="3" condim="3" friction="1 0.005 0.0001" rgba="0.6 0.55 0.45 1"/>
    </default>

    <default class="strider">
      <joint type="hinge" limited="true" damping="1" armature="0.03" frictionloss="0"/>
      <motor ctrllimited="true" forcelimited="true" gear="1"/>
      <!-- the collision primitives are also what is drawn (group 0) -->
      <geom contype="2" conaffinity="1" condim="3" friction="1 0.005 0.0001" rgba="0.55 0.62 0.72 1"/>
      <site type="sphere" size="0.008" rgba="1 0.3 0.1 0.8" group="4"/>

      <!-- armature = reflected rotor inertia (J_rotor N^2), order-of-magnitude estimates -->
      <default class="strider_leg">
        <joint damping="1" armature="0.04"/>
      </default>
      <default class="strider_trunk">
        <joint damping="1" armature="0.04"/>
      </default>
      <default class="strider_arm">
        <joint damping="0.8" armature="0.02"/>
      </default>
      <default class="strider_wrist">
        <joint damping="0.5" armature="0.01"/>
      </default>
      <default class="strider_neck">
        <joint damping="0.5" armature="0.01"/>
      </default>
      <default class="strider_foot">
        <!-- 0.20 x 0.10 m foot, 25 mm thick; its bottom face holds the sole site -->
        <geom type="box" size="0.1 0.05 0.0125" rgba="0.2 0.2 0.22 1"/>
      </default>
      <default class="strider_frame">
        <site/>
      </default>
    </default>
  </default>
</mujoco>
