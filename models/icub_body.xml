<!-- iCub V2.5 body tree (content of the root_link body; the including file opens root_link).
     Kinematics, masses, CoMs and URDF inertias from robotology/icub-models iCubGazeboV2_5
     (CC BY-SA 4.0). Frames: body frame = URDF child-link frame, joint at the body origin.
     Geometry: primitive approximations; see README.md. -->
<mujoco>
  <!-- visual meshes: begin (scripts/make-icub-visuals.py) -->
  <geom class="visual" mesh="root_link" pos="-0.0364 0 0.032" quat="0.5 0.5 -0.5 -0.5" rgba="0.9 0.9 0.9 1"/>
  <!-- visual meshes: end -->
  <inertial pos="0.024882 0.000104 -0.044081" mass="5.09143" fullinertia="2.491e-02 1.397e-02 2.021e-02 -1.555e-05 1.710e-03 5.935e-06"/>
  <geom class="trunk" type="box" size="0.06 0.065 0.055" pos="0.015 0 -0.05"/>
  <body name="r_hip_1" pos="0.006451 0.026 -0.119913" quat="0 0 0 -1">
    <!-- visual meshes: begin (scripts/make-icub-visuals.py) -->
    <geom class="visual" mesh="r_hip_1" pos="0.0428515 0.026 0.151913" quat="0.5 0.5 0.5 0.5" rgba="0.9 0.9 0.9 1"/>
    <!-- visual meshes: end -->
    <joint name="r_hip_pitch" class="leg_torso" axis="0 -1 0" range="-0.7854 2.3387"/>
    <inertial pos="-0.000515 -0.038075 -0.000071" mass="0.919978" fullinertia="5.800e-04 4.043e-04 5.747e-04 1.111e-06 -7.695e-07 -1.269e-06"/>
    <geom class="trunk" type="capsule" size="0.035" fromto="0 0 0 0 -0.0441 0"/>
    <body name="r_hip_2" pos="0 -0.0441 0">
      <!-- visual meshes: begin (scripts/make-icub-visuals.py) -->
      <geom class="visual" mesh="r_hip_2" pos="0.0428515 0.0701 0.151913" quat="0.5 0.5 0.5 0.5" rgba="0.9 0.9 0.9 1"/>
      <geom class="visual" mesh="r_upper_thigh" pos="0.0427727 0.0701139 0.151913" quat="0.5 0.5 0.5 0.5" rgba="0.635 0.137 0.114 1"/>
      <!-- visual meshes: end -->
      <joint name="r_hip_roll" class="leg_torso" axis="-1 0 0" range="-0.3491 2.0944"/>
      <!-- placeholder URDF inertia replaced: mesh-est, axisymmetric about origin->CoM -->
      <inertial pos="-0.000961 0.000076 -0.053748" quat="0.008967 -0.078835 -0.996847 0" mass="0.539454" diaginertia="6.302e-04 6.302e-04 2.790e-04"/>
      <geom class="trunk" type="capsule" size="0.04" fromto="0 0 0 0 0 -0.07"/>
      <body name="r_upper_leg" pos="-0.000936 0.000014 -0.0887">
        <!-- visual meshes: begin (scripts/make-icub-visuals.py) -->
        <geom class="visual" mesh="r_thigh" pos="0.043709 0.0701 0.240813" quat="0.5 0.5 0.5 0.5" rgba="0.635 0.137 0.114 1"/>
        <!-- visual meshes: end -->
        <joint name="r_hip_yaw" class="leg_torso" axis="0 0 -1" range="-1.3963 1.3963"/>
        <inertial pos="0.0034 -0.000029 -0.078954" mass="1.8035" fullinertia="6.467e-03 6.478e-03 1.459e-03 5.482e-06 -1.366e-04 1.296e-04"/>
        <geom class="trunk" type="capsule" size="0.04" fromto="0.0009 0 0.0087 0 0 -0.1158"/>
        <body name="r_lower_leg" pos="0 0 -0.145825">
          <!-- visual meshes: begin (scripts/make-icub-visuals.py) -->
          <geom class="visual" mesh="r_shank" pos="0.043709 0.0701 0.386638" quat="0.5 0.5 0.5 0.5" rgba="0.635 0.137 0.114 1"/>
          <!-- visual meshes: end -->
          <joint name="r_knee" class="leg_torso" axis="0 -1 0" range="-2.1642 0.0698"/>
          <inertial pos="0.001236 -0.003513 -0.088794" mass="1.472" fullinertia="4.574e-03 4.240e-03 1.521e-03 -5.556e-05 -2.641e-04 2.288e-04"/>
          <geom class="trunk" type="capsule" size="0.037" fromto="0 0 -0.01 0 0 -0.1655"/>
          <body name="r_ankle_1" pos="0 0 -0.2005">
            <!-- visual meshes: begin (scripts/make-icub-visuals.py) -->
            <geom class="visual" mesh="r_ankle" pos="0.043709 0.0701 0.587138" quat="0.5 0.5 0.5 0.5" rgba="0.9 0.9 0.9 1"/>
            <!-- visual meshes: end -->
            <joint name="r_ankle_pitch" class="leg_torso" axis="0 1 0" range="-0.6109 0.6109"/>
            <inertial pos="0.015144 -0.000869 0.000042" mass="0.6803" fullinertia="3.082e-04 4.046e-04 4.486e-04 -3.013e-05 2.573e-06 7.498e-07"/>
            <geom class="trunk" type="sphere" size="0.028" pos="0 0 0"/>
            <body name="r_ankle_2" pos="0 0 0">
              <!-- visual meshes: begin (scripts/make-icub-visuals.py) -->
              <geom class="visual" mesh="r_foot" pos="0.0437878 0.0700861 0.587138" quat="0.5 0.5 0.5 0.5" rgba="0.9 0.9 0.9 1"/>
              <geom class="visual" mesh="r_sole" pos="0.043709 0.0701 0.586938" quat="0.5 0.5 0.5 0.5" rgba="0.635 0.137 0.114 1"/>
              <!-- visual meshes: end -->
              <joint name="r_ankle_roll" class="leg_torso" axis="-1 0 0" range="-0.4363 0.4363"/>
              <!-- placeholder URDF inertia replaced: mesh-est, axisymmetric about origin->CoM -->
              <inertial pos="0.018253 -0.003173 -0.050829" quat="0.173875 0.168657 0.970218 0" mass="0.647988" diaginertia="8.065e-04 8.065e-04 3.772e-04"/>
              <geom name="r_sole_box" class="sole" pos="0.0265 -0.005 -0.0595"/>
              <geom class="foot_visual" type="box" size="0.055 0.03 0.018" pos="0.02 -0.003 -0.037"/>
              <site name="r_sole" class="frame" pos="0 0 -0.0645"/>
            </body>
          </body>
        </body>
      </body>
    </body>
  </body>
  <body name="torso_1" pos="0 0.027046 0" quat="0.5 0.5 -0.5 -0.5">
    <!-- visual meshes: begin (scripts/make-icub-visuals.py) -->
    <geom class="visual" mesh="lap_belt_1" pos="0.0270463 0.032 0.0364" quat="1 0 0 0" rgba="0.9 0.9 0.9 1"/>
    <!-- visual meshes: end -->
    <joint name="torso_pitch" class="leg_torso" axis="1 0 0" range="-0.3491 1.2217"/>
    <inertial pos="0.027092 0.029148 -0.00044" mass="0.67144" fullinertia="4.091e-04 3.841e-04 2.994e-04 -1.045e-06 -1.025e-06 6.507e-06"/>
    <geom class="trunk" type="sphere" size="0.04" pos="0.027 0.02 0"/>
    <body name="torso_2" pos="0.027046 0.032 -0.057345">
      <!-- visual meshes: begin (scripts/make-icub-visuals.py) -->
      <geom class="visual" mesh="lap_belt_2" pos="0 0.1433 0.0386531" quat="1 0 0 0" rgba="0.9 0.9 0.9 1"/>
      <!-- visual meshes: end -->
      <joint name="torso_roll" class="leg_torso" axis="0 0 -1" range="-0.5236 0.5236"/>
      <inertial pos="-0.000114 0.036153 0.057096" mass="0.425685" fullinertia="8.292e-04 4.365e-04 6.048e-04 2.370e-08 9.252e-08 -1.748e-07"/>
      <geom class="trunk" type="sphere" size="0.04" pos="0 0.018 0.0573"/>
      <body name="chest" pos="0 0.05 0.062842">
        <!-- visual meshes: begin (scripts/make-icub-visuals.py) -->
        <geom class="visual" mesh="chest_bb" pos="0 0.0928 -0.024189" quat="1 0 0 0" rgba="0.635 0.137 0.114 1"/>
        <!-- visual meshes: end -->
        <joint name="torso_yaw" class="leg_torso" axis="0 -1 0" range="-0.8727 0.8727"/>
        <inertial pos="0.000189 0.073091 -0.047238" mass="7.638" fullinertia="4.303e-02 4.408e-02 2.606e-02 2.911e-05 1.820e-04 -4.291e-04"/>
        <geom class="trunk" type="box" size="0.075 0.085 0.09" pos="0 0.083 -0.0305" quat="0.5 -0.5 0.5 0.5"/>
        <site name="torso" class="frame" pos="0 0 0"/>
        <body name="neck_1" pos="-0.0143 0.172797 0.005312">
          <!-- visual meshes: begin (scripts/make-icub-visuals.py) -->
          <geom class="visual" mesh="neck_1" pos="0.0143 -0.079997 -0.0295008" quat="1 0 0 0" rgba="0.9 0.9 0.9 1"/>
          <!-- visual meshes: end -->
          <joint name="neck_pitch" class="neck" axis="-1 0 0" range="-0.6981 0.384"/>
          <!-- placeholder URDF inertia replaced: mesh-est, axisymmetric about origin->CoM -->
          <inertial pos="0.014371 0.006567 -0.006384" quat="0.559187 -0.344569 0.754043 0" mass="0.125793" diaginertia="3.624e-05 3.624e-05 2.766e-05"/>
          <geom class="trunk" type="sphere" size="0.025" pos="0.0143 0.0002 0"/>
          <body name="neck_2" pos="0.0143 0.0095 0.0208">
            <!-- visual meshes: begin (scripts/make-icub-visuals.py) -->
            <geom class="visual" mesh="neck_2" pos="0 -0.089497 -0.0503008" quat="1 0 0 0" rgba="0.9 0.9 0.9 1"/>
            <!-- visual meshes: end -->
            <joint name="neck_roll" class="neck" axis="0 0 1" range="-0.3491 0.3491"/>
            <!-- placeholder URDF inertia replaced: mesh-est, axisymmetric about origin->CoM -->
            <inertial pos="-0.000089 0.035225 -0.019545" quat="0.507357 -0.861733 -0.002177 0" mass="0.177087" diaginertia="1.272e-04 1.272e-04 3.533e-05"/>
            <geom class="trunk" type="capsule" size="0.025" fromto="0 -0.0093 -0.0208 0 0.0257 -0.0208"/>
            <body name="head" pos="0 -0.022344 -0.0208">
              <!-- visual meshes: begin (scripts/make-icub-visuals.py) -->
              <geom class="visual" mesh="head" pos="0 -0.067153 -0.0295008" quat="1 0 0 0" rgba="1 1 1 1"/>
              <!-- visual meshes: end -->
              <joint name="neck_yaw" class="neck" axis="0 1 0" range="-0.8727 0.8727"/>
              <inertial pos="-0.000574 0.113511 -0.007539" mass="1.50691" fullinertia="6.805e-03 6.347e-03 4.781e-03 -1.603e-05 7.282e-05 2.921e-04"/>
              <geom class="trunk" type="box" size="0.09 0.075 0.09" pos="0 0.118 -0.0058" quat="0.5 -0.5 0.5 0.5"/>
            </body>
          </body>
        </body>
        <body name="r_shoulder_1" pos="-0.120016 0.0928 0.007969" quat="0 0.258819 0 0.965926">
          <!-- visual meshes: begin (scripts/make-icub-visuals.py) -->
          <geom class="visual" mesh="r_shoulder_1" pos="0.0990079 0 -0.0265292" quat="1 0 0 0" rgba="0.9 0.9 0.9 1"/>
          <!-- visual meshes: end -->
          <joint name="r_shoulder_pitch" class="arm" axis="-0.965926 0 0.258819" range="-1.6668 0.1745"/>
          <!-- placeholder URDF inertia replaced: mesh-est, axisymmetric about origin->CoM -->
          <inertial pos="-0.012266 0.000032 -0.003211" quat="0.611046 -0.002065 -0.791593 0" mass="0.114862" diaginertia="2.144e-05 2.144e-05 1.102e-05"/>
          <geom class="trunk" type="sphere" size="0.03" pos="-0.0002 0 -0.0032"/>
          <body name="r_shoulder_2" pos="-0.00758 0 0.01421" quat="0.707107 -0.183013 0 -0.683013">
            <!-- visual meshes: begin (scripts/make-icub-visuals.py) -->
            <geom class="visual" mesh="r_shoulder_2" pos="0.106588 2.31915e-07 -0.0407392" quat="1 0 0 0" rgba="0.9 0.9 0.9 1"/>
            <!-- visual meshes: end -->
            <joint name="r_shoulder_roll" class="arm" axis="-0.258819 0 -0.965926" range="0 2.8065"/>
            <!-- placeholder URDF inertia replaced: mesh-est, axisymmetric about origin->CoM -->
            <inertial pos="-0.021414 0.000272 -0.01944" quat="0.404891 -0.011613 -0.914291 0" mass="0.238162" diaginertia="1.437e-04 1.437e-04 8.849e-05"/>
            <geom class="trunk" type="sphere" size="0.035" pos="-0.003 0 -0.0114"/>
            <body name="r_shoulder_3" pos="-0.025346 0 -0.005388" quat="0.991445 -0.126079 0 0.033783">
              <!-- visual meshes: begin (scripts/make-icub-visuals.py) -->
              <geom class="visual" mesh="r_upper_arm" pos="0.131934 0 -0.0353516" quat="1 0 0 0" rgba="0.9 0.9 0.9 1"/>
              <geom class="visual" mesh="r_elbow" pos="0.131934 0 -0.0353516" quat="1 0 0 0" rgba="0.635 0.137 0.114 1"/>
              <!-- visual meshes: end -->
              <joint name="r_shoulder_yaw" class="arm" axis="0.965926 0 -0.258819" range="-0.6458 1.3963"/>
              <!-- placeholder URDF inertia replaced: mesh-est, axisymmetric about origin->CoM -->
              <inertial pos="-0.063216 0.000083 0.025614" quat="0.829315 -0.000734 -0.558781 0" mass="1.10423" diaginertia="1.841e-03 1.841e-03 9.246e-04"/>
              <geom class="trunk" type="capsule" size="0.033" fromto="0.0223 0 -0.006 -0.1275 0 0.0497"/>
              <body name="r_elbow_1" pos="-0.127457 -0.0225 0.049681">
                <!-- visual meshes: begin (scripts/make-icub-visuals.py) -->
                <geom class="visual" mesh="r_elbow_prosup" pos="0.25939 0.0224999 -0.0850326" quat="1 0 0 0" rgba="0.635 0.137 0.114 1"/>
                <!-- visual meshes: end -->
                <joint name="r_elbow" class="arm" axis="0 1 0" range="0.2618 1.85"/>
                <!-- placeholder URDF inertia replaced: mesh-est, axisymmetric about origin->CoM -->
                <inertial pos="-0.006739 0.018802 -0.004658" quat="0.621644 -0.737368 -0.264287 0" mass="0.267903" diaginertia="9.629e-05 9.629e-05 6.350e-05"/>
                <geom class="arm" type="sphere" size="0.027" pos="0 0.0225 0"/>
                <body name="r_forearm" pos="-0.038462 0.0225 -0.005223">
                  <!-- visual meshes: begin (scripts/make-icub-visuals.py) -->
                  <geom class="visual" mesh="r_forearm" pos="0.296887 0 -0.0795506" quat="1 0 0 0" rgba="0.635 0.137 0.114 1"/>
                  <!-- visual meshes: end -->
                  <joint name="r_wrist_prosup" class="wrist" axis="0.965926 0 -0.258819" range="-1.0472 1.0472"/>
                  <inertial pos="-0.040439 -0.000328 0.005327" mass="0.6347" fullinertia="3.700e-04 6.723e-04 5.536e-04 -1.654e-06 1.054e-04 1.146e-06"/>
                  <geom class="arm" type="capsule" size="0.028" fromto="0.0385 0 0.0052 -0.1029 0 0.0276"/>
                  <body name="r_wrist_1" pos="-0.103505 0.000007 0.025198">
                    <!-- visual meshes: begin (scripts/make-icub-visuals.py) -->
                    <geom class="visual" mesh="r_wrist_pitch" pos="0.400392 -7e-06 -0.104748" quat="1 0 0 0" rgba="0.9 0.9 0.9 1"/>
                    <!-- visual meshes: end -->
                    <joint name="r_wrist_pitch" class="wrist" axis="0.258819 0 0.965926" range="-1.3963 0.4363"/>
                    <!-- placeholder URDF inertia replaced: mesh-est, axisymmetric about origin->CoM -->
                    <inertial pos="0.000986 -0.001176 0.004101" quat="0.984015 0.136467 0.114418 0" mass="0.036262" diaginertia="5.085e-06 5.085e-06 1.680e-06"/>
                    <geom class="arm" type="sphere" size="0.022" pos="0.0006 0 0.0024"/>
                    <body name="r_hand" pos="0.000634 -0.0195 0.002367">
                      <!-- visual meshes: begin (scripts/make-icub-visuals.py) -->
                      <geom class="visual" mesh="r_hand" pos="0.399758 0.0194929 -0.107115" quat="1 0 0 0" rgba="0.9 0.9 0.9 1"/>
                      <!-- visual meshes: end -->
                      <joint name="r_wrist_yaw" class="wrist" axis="0 -1 0" range="-0.3491 0.4363"/>
                      <!-- placeholder URDF inertia replaced: mesh-est principal values, plate-like hand: smallest about the wrist->CoM axis, largest about the palm normal (body y) -->
                      <inertial pos="-0.064668 0.0056 0.022681" quat="0.167864 0 -0.98581 0" mass="0.248289" diaginertia="1.491e-04 4.181e-04 3.116e-04"/>
                      <geom class="arm" type="box" size="0.04 0.02 0.078" pos="-0.0758 0.0195 0.0203" quat="0.608761 0 0.793353 0"/>
                      <site name="r_hand" class="frame" pos="-0.057654 -0.005557 0.013694" quat="0.092296 0.092296 -0.701057 0.701058"/>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
        <body name="l_shoulder_1" pos="0.120016 0.0928 0.007969">
          <!-- visual meshes: begin (scripts/make-icub-visuals.py) -->
          <geom class="visual" mesh="l_shoulder_1" pos="-0.120257 0 -0.032223" quat="1 0 0 0" rgba="0.9 0.9 0.9 1"/>
          <!-- visual meshes: end -->
          <joint name="l_shoulder_pitch" class="arm" axis="0.965926 0 0.258819" range="-1.6668 0.1745"/>
          <!-- placeholder URDF inertia replaced: mesh-est, axisymmetric about origin->CoM -->
          <inertial pos="-0.008985 -0.000033 -0.0089" quat="0.384879 0.00339 -0.922961 0" mass="0.114882" diaginertia="2.153e-05 2.153e-05 1.102e-05"/>
          <geom class="trunk" type="sphere" size="0.03" pos="0.0014 0 -0.0028"/>
          <body name="l_shoulder_2" pos="-0.013671 0 0.00852" quat="0.707107 0.183013 0 -0.683013">
            <!-- visual meshes: begin (scripts/make-icub-visuals.py) -->
            <geom class="visual" mesh="l_shoulder_2" pos="-0.106587 1.10801e-07 -0.0407434" quat="1 0 0 0" rgba="0.9 0.9 0.9 1"/>
            <!-- visual meshes: end -->
            <joint name="l_shoulder_roll" class="arm" axis="-0.258819 0 0.965926" range="0 2.8065"/>
            <!-- placeholder URDF inertia replaced: mesh-est, axisymmetric about origin->CoM -->
            <inertial pos="0.021475 0.000269 -0.019411" quat="0.405877 -0.011447 0.913856 0" mass="0.238162" diaginertia="1.460e-04 1.460e-04 8.955e-05"/>
            <geom class="trunk" type="sphere" size="0.035" pos="0.003 0 -0.0114"/>
            <body name="l_shoulder_3" pos="0.025314 0 -0.005401" quat="0.991445 -0.126079 0 -0.033783">
              <!-- visual meshes: begin (scripts/make-icub-visuals.py) -->
              <geom class="visual" mesh="l_upper_arm" pos="-0.131901 0 -0.0353428" quat="1 0 0 0" rgba="0.9 0.9 0.9 1"/>
              <geom class="visual" mesh="l_elbow" pos="-0.131901 0 -0.0353428" quat="1 0 0 0" rgba="0.635 0.137 0.114 1"/>
              <!-- visual meshes: end -->
              <joint name="l_shoulder_yaw" class="arm" axis="0.965926 0 0.258819" range="-0.6458 1.3963"/>
              <!-- placeholder URDF inertia replaced: mesh-est, axisymmetric about origin->CoM -->
              <inertial pos="0.063319 0.000122 0.025614" quat="0.829157 -0.001077 0.559015 0" mass="1.10593" diaginertia="1.827e-03 1.827e-03 9.277e-04"/>
              <geom class="trunk" type="capsule" size="0.033" fromto="-0.0223 0 -0.006 0.1275 0 0.0497"/>
              <body name="l_elbow_1" pos="0.127489 -0.034 0.04969">
                <!-- visual meshes: begin (scripts/make-icub-visuals.py) -->
                <geom class="visual" mesh="l_elbow_prosup" pos="-0.25939 0.0339999 -0.0850326" quat="1 0 0 0" rgba="0.635 0.137 0.114 1"/>
                <!-- visual meshes: end -->
                <joint name="l_elbow" class="arm" axis="0 -1 0" range="0.2618 1.85"/>
                <!-- placeholder URDF inertia replaced: mesh-est, axisymmetric about origin->CoM -->
                <inertial pos="0.006739 0.030302 -0.004658" quat="0.652537 -0.739686 0.164502 0" mass="0.267903" diaginertia="9.434e-05 9.434e-05 6.284e-05"/>
                <geom class="arm" type="sphere" size="0.027" pos="0 0.034 0"/>
                <body name="l_forearm" pos="0.038462 0.034 -0.005223">
                  <!-- visual meshes: begin (scripts/make-icub-visuals.py) -->
                  <geom class="visual" mesh="l_forearm" pos="-0.296887 0 -0.0795506" quat="1 0 0 0" rgba="0.635 0.137 0.114 1"/>
                  <!-- visual meshes: end -->
                  <joint name="l_wrist_prosup" class="wrist" axis="0.965926 0 0.258819" range="-1.0472 1.0472"/>
                  <inertial pos="0.040451 -0.000686 0.005324" mass="0.636185" fullinertia="3.714e-04 6.742e-04 5.571e-04 4.346e-06 -1.059e-04 4.052e-06"/>
                  <geom class="arm" type="capsule" size="0.028" fromto="-0.0385 0 0.0052 0.1028 0 0.0279"/>
                  <body name="l_wrist_1" pos="0.103428 0.000007 0.025487">
                    <!-- visual meshes: begin (scripts/make-icub-visuals.py) -->
                    <geom class="visual" mesh="l_wrist_pitch" pos="-0.400315 -7e-06 -0.105038" quat="1 0 0 0" rgba="0.9 0.9 0.9 1"/>
                    <!-- visual meshes: end -->
                    <joint name="l_wrist_pitch" class="wrist" axis="0.258819 0 -0.965926" range="-1.3963 0.4363"/>
                    <!-- placeholder URDF inertia replaced: mesh-est, axisymmetric about origin->CoM -->
                    <inertial pos="-0.000981 -0.001178 0.004083" quat="0.983918 0.137259 -0.114305 0" mass="0.036215" diaginertia="5.048e-06 5.048e-06 1.687e-06"/>
                    <geom class="arm" type="sphere" size="0.022" pos="-0.0006 0 0.0024"/>
                    <body name="l_hand" pos="-0.000634 -0.0195 0.002367">
                      <!-- visual meshes: begin (scripts/make-icub-visuals.py) -->
                      <geom class="visual" mesh="l_hand" pos="-0.39968 0.0194929 -0.107405" quat="1 0 0 0" rgba="0.9 0.9 0.9 1"/>
                      <!-- visual meshes: end -->
                      <joint name="l_wrist_yaw" class="wrist" axis="0 1 0" range="-0.3491 0.4363"/>
                      <!-- placeholder URDF inertia replaced: mesh-est principal values, plate-like hand: smallest about the wrist->CoM axis, largest about the palm normal (body y) -->
                      <inertial pos="0.064768 0.00563 0.02266" quat="0.985875 0 -0.167484 0" mass="0.247806" diaginertia="1.518e-04 4.236e-04 3.140e-04"/>
                      <geom class="arm" type="box" size="0.04 0.02 0.078" pos="0.0758 0.0195 0.0203" quat="0 0.793353 0 -0.608761"/>
                      <site name="l_hand" class="frame" pos="0.057654 -0.005557 0.013694" quat="0.701058 -0.701057 -0.092296 -0.092296"/>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </body>
  <body name="l_hip_1" pos="0.006451 -0.026 -0.119913" quat="0 0 0 -1">
    <!-- visual meshes: begin (scripts/make-icub-visuals.py) -->
    <geom class="visual" mesh="l_hip_1" pos="0.0428515 -0.026 0.151913" quat="0.5 0.5 0.5 0.5" rgba="0.9 0.9 0.9 1"/>
    <!-- visual meshes: end -->
    <joint name="l_hip_pitch" class="leg_torso" axis="0 -1 0" range="-0.7854 2.3387"/>
    <inertial pos="-0.000511 0.038092 -0.000083" mass="0.919725" fullinertia="5.790e-04 4.045e-04 5.733e-04 -9.645e-07 -1.060e-06 1.185e-06"/>
    <geom class="trunk" type="capsule" size="0.035" fromto="0 0 0 0 0.0441 0"/>
    <body name="l_hip_2" pos="0 0.0441 0">
      <!-- visual meshes: begin (scripts/make-icub-visuals.py) -->
      <geom class="visual" mesh="l_hip_2" pos="0.0428515 -0.0701 0.151913" quat="0.5 0.5 0.5 0.5" rgba="0.9 0.9 0.9 1"/>
      <geom class="visual" mesh="l_upper_thigh" pos="0.0428789 -0.0700248 0.151913" quat="0.5 0.5 0.5 0.5" rgba="0.635 0.137 0.114 1"/>
      <!-- visual meshes: end -->
      <joint name="l_hip_roll" class="leg_torso" axis="1 0 0" range="-0.3491 2.0944"/>
      <!-- placeholder URDF inertia replaced: mesh-est, axisymmetric about origin->CoM -->
      <inertial pos="-0.001071 0.000096 -0.053523" quat="0.010044 -0.089273 -0.995957 0" mass="0.542199" diaginertia="6.291e-04 6.291e-04 2.811e-04"/>
      <geom class="trunk" type="capsule" size="0.04" fromto="0 0 0 0 0 -0.07"/>
      <body name="l_upper_leg" pos="-0.00083 0.000075 -0.0887">
        <!-- visual meshes: begin (scripts/make-icub-visuals.py) -->
        <geom class="visual" mesh="l_thigh" pos="0.0437091 -0.0701 0.240813" quat="0.5 0.5 0.5 0.5" rgba="0.635 0.137 0.114 1"/>
        <!-- visual meshes: end -->
        <joint name="l_hip_yaw" class="leg_torso" axis="0 0 1" range="-1.3963 1.3963"/>
        <inertial pos="0.003387 0.000102 -0.078916" mass="1.8084" fullinertia="6.476e-03 6.485e-03 1.463e-03 -3.974e-06 -1.368e-04 -1.242e-04"/>
        <geom class="trunk" type="capsule" size="0.04" fromto="0.0008 -0.0001 0.0087 0 0 -0.1158"/>
        <body name="l_lower_leg" pos="0 0 -0.145825">
          <!-- visual meshes: begin (scripts/make-icub-visuals.py) -->
          <geom class="visual" mesh="l_shank" pos="0.0437091 -0.0701 0.386638" quat="0.5 0.5 0.5 0.5" rgba="0.635 0.137 0.114 1"/>
          <!-- visual meshes: end -->
          <joint name="l_knee" class="leg_torso" axis="0 -1 0" range="-2.1642 0.0698"/>
          <inertial pos="0.001 0.003497 -0.088567" mass="1.4724" fullinertia="4.570e-03 4.237e-03 1.522e-03 6.762e-05 -2.331e-04 -2.396e-04"/>
          <geom class="trunk" type="capsule" size="0.037" fromto="0 0 -0.01 0 0 -0.1655"/>
          <body name="l_ankle_1" pos="0 0 -0.2005">
            <!-- visual meshes: begin (scripts/make-icub-visuals.py) -->
            <geom class="visual" mesh="l_ankle" pos="0.0437091 -0.0701 0.587138" quat="0.5 0.5 0.5 0.5" rgba="0.9 0.9 0.9 1"/>
            <!-- visual meshes: end -->
            <joint name="l_ankle_pitch" class="leg_torso" axis="0 1 0" range="-0.6109 0.6109"/>
            <inertial pos="0.015153 0.000902 0.000042" mass="0.6798" fullinertia="3.076e-04 4.045e-04 4.479e-04 3.047e-05 2.573e-06 -1.132e-06"/>
            <geom class="trunk" type="sphere" size="0.028" pos="0 0 0"/>
            <body name="l_ankle_2" pos="0 0 0">
              <!-- visual meshes: begin (scripts/make-icub-visuals.py) -->
              <geom class="visual" mesh="l_foot" pos="0.0436817 -0.0701752 0.587138" quat="0.5 0.5 0.5 0.5" rgba="0.9 0.9 0.9 1"/>
              <geom class="visual" mesh="l_sole" pos="0.0437091 -0.0701 0.586938" quat="0.5 0.5 0.5 0.5" rgba="0.635 0.137 0.114 1"/>
              <!-- visual meshes: end -->
              <joint name="l_ankle_roll" class="leg_torso" axis="1 0 0" range="-0.4363 0.4363"/>
              <!-- placeholder URDF inertia replaced: mesh-est, axisymmetric about origin->CoM -->
              <inertial pos="0.018294 0.003177 -0.050821" quat="0.174251 -0.168485 0.97018 0" mass="0.64809" diaginertia="8.145e-04 8.145e-04 3.766e-04"/>
              <geom name="l_sole_box" class="sole" pos="0.0265 0.005 -0.0595"/>
              <geom class="foot_visual" type="box" size="0.055 0.03 0.018" pos="0.02 0.003 -0.037"/>
              <site name="l_sole" class="frame" pos="0 0 -0.0645"/>
            </body>
          </body>
        </body>
      </body>
    </body>
  </body>
</mujoco>
