<!-- Compiler, physics options, default classes and materials shared by every iCub model.
     Included at the top level of each model file; see README.md for the choices. -->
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
  <include file="icub_meshes.xml"/>

  <default>
    <!-- Collision bits: 1 = environment, 2 = robot trunk/legs/head/upper arms, 4 = forearms/hands
         (and a carried payload). A pair collides when one's contype meets the other's conaffinity,
         so the robot never collides with itself except forearms/hands against the trunk and legs,
         and everything on the robot collides with the environment. -->
    <default class="environment">
      <geom contype="1" conaffinity="6" condim="3" friction="1 0.005 0.0001" rgba="0.6 0.55 0.45 1"/>
    </default>
    <default class="payload">
      <!-- collides with environment and trunk, not with the hand that carries it; frictionless -->
      <geom contype="4" conaffinity="3" condim="1" rgba="0.85 0.2 0.15 1"/>
    </default>

    <default class="icub">
      <!-- URDF damping is 1 N.m.s/rad; armature = reflected rotor inertia J_rotor * N^2
           (harmonic drives, N ~ 100), per joint group below. -->
      <joint type="hinge" limited="true" damping="1" armature="0.02" frictionloss="0"/>
      <motor ctrllimited="true" forcelimited="true" gear="1"/>
      <!-- Collision primitives are in group 3, which renderers hide by default: what is drawn is
           the visual meshes (group 1). -->
      <geom contype="2" conaffinity="5" condim="3" friction="1 0.005 0.0001" rgba="0.75 0.75 0.78 1" group="3"/>
      <site type="sphere" size="0.008" rgba="1 0.3 0.1 0.8" group="4"/>

      <default class="leg_torso">
        <joint armature="0.03"/>
      </default>
      <default class="arm">
        <joint armature="0.02"/>
        <geom contype="4" conaffinity="3" rgba="0.85 0.85 0.88 1"/>
      </default>
      <default class="neck">
        <joint armature="0.01"/>
      </default>
      <default class="wrist">
        <!-- wrist motors can give only 0.45-0.65 N.m: with the URDF damping of 1 they could not
             exceed about 0.5 rad/s, so the small wrist drives get 0.1 -->
        <joint damping="0.1" armature="0.005"/>
      </default>
      <default class="trunk">
        <geom rgba="0.75 0.75 0.78 1"/>
      </default>
      <default class="sole">
        <!-- 0.160 x 0.072 sole, 10 mm thick; its bottom face is the sole frame (site l_sole/r_sole) -->
        <geom type="box" size="0.08 0.036 0.005" rgba="0.2 0.2 0.22 1"/>
      </default>
      <default class="foot_visual">
        <geom contype="0" conaffinity="0" group="3" rgba="0.7 0.7 0.72 1"/>
      </default>
      <default class="visual">
        <!-- the URDF's meshes (icub_meshes.xml): drawn, never colliding, no mass -->
        <geom type="mesh" contype="0" conaffinity="0" group="1" density="0"/>
      </default>
      <default class="frame">
        <site/>
      </default>
    </default>
  </default>
</mujoco>
