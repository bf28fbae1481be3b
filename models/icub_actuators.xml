<!-- One torque motor per joint, named like the joint. Limits (N.m): arm, torso and neck from the
     iCubGenova03 URDF efforts, legs from the iCubGazeboV2_5 URDF efforts; left = right. -->
<mujoco>
  <actuator>
    <motor name="r_hip_pitch" joint="r_hip_pitch" class="icub" ctrlrange="-55.5 55.5" forcerange="-55.5 55.5"/>
    <motor name="r_hip_roll" joint="r_hip_roll" class="icub" ctrlrange="-37 37" forcerange="-37 37"/>
    <motor name="r_hip_yaw" joint="r_hip_yaw" class="icub" ctrlrange="-37 37" forcerange="-37 37"/>
    <motor name="r_knee" joint="r_knee" class="icub" ctrlrange="-37 37" forcerange="-37 37"/>
    <motor name="r_ankle_pitch" joint="r_ankle_pitch" class="icub" ctrlrange="-37 37" forcerange="-37 37"/>
    <motor name="r_ankle_roll" joint="r_ankle_roll" class="icub" ctrlrange="-37 37" forcerange="-37 37"/>
    <motor name="torso_pitch" joint="torso_pitch" class="icub" ctrlrange="-36 36" forcerange="-36 36"/>
    <motor name="torso_roll" joint="torso_roll" class="icub" ctrlrange="-80 80" forcerange="-80 80"/>
    <motor name="torso_yaw" joint="torso_yaw" class="icub" ctrlrange="-80 80" forcerange="-80 80"/>
    <motor name="neck_pitch" joint="neck_pitch" class="icub" ctrlrange="-20 20" forcerange="-20 20"/>
    <motor name="neck_roll" joint="neck_roll" class="icub" ctrlrange="-20 20" forcerange="-20 20"/>
    <motor name="neck_yaw" joint="neck_yaw" class="icub" ctrlrange="-20 20" forcerange="-20 20"/>
    <motor name="r_shoulder_pitch" joint="r_shoulder_pitch" class="icub" ctrlrange="-84 84" forcerange="-84 84"/>
    <motor name="r_shoulder_roll" joint="r_shoulder_roll" class="icub" ctrlrange="-84 84" forcerange="-84 84"/>
    <motor name="r_shoulder_yaw" joint="r_shoulder_yaw" class="icub" ctrlrange="-34 34" forcerange="-34 34"/>
    <motor name="r_elbow" joint="r_elbow" class="icub" ctrlrange="-20 20" forcerange="-20 20"/>
    <motor name="r_wrist_prosup" joint="r_wrist_prosup" class="icub" ctrlrange="-0.45 0.45" forcerange="-0.45 0.45"/>
    <motor name="r_wrist_pitch" joint="r_wrist_pitch" class="icub" ctrlrange="-0.65 0.65" forcerange="-0.65 0.65"/>
    <motor name="r_wrist_yaw" joint="r_wrist_yaw" class="icub" ctrlrange="-0.65 0.65" forcerange="-0.65 0.65"/>
    <motor name="l_shoulder_pitch" joint="l_shoulder_pitch" class="icub" ctrlrange="-84 84" forcerange="-84 84"/>
    <motor name="l_shoulder_roll" joint="l_shoulder_roll" class="icub" ctrlrange="-84 84" forcerange="-84 84"/>
    <motor name="l_shoulder_yaw" joint="l_shoulder_yaw" class="icub" ctrlrange="-34 34" forcerange="-34 34"/>
    <motor name="l_elbow" joint="l_elbow" class="icub" ctrlrange="-20 20" forcerange="-20 20"/>
    <motor name="l_wrist_prosup" joint="l_wrist_prosup" class="icub" ctrlrange="-0.45 0.45" forcerange="-0.45 0.45"/>
    <motor name="l_wrist_pitch" joint="l_wrist_pitch" class="icub" ctrlrange="-0.65 0.65" forcerange="-0.65 0.65"/>
    <motor name="l_wrist_yaw" joint="l_wrist_yaw" class="icub" ctrlrange="-0.65 0.65" forcerange="-0.65 0.65"/>
    <motor name="l_hip_pitch" joint="l_hip_pitch" class="icub" ctrlrange="-55.5 55.5" forcerange="-55.5 55.5"/>
    <motor name="l_hip_roll" joint="l_hip_roll" class="icub" ctrlrange="-37 37" forcerange="-37 37"/>
    <motor name="l_hip_yaw" joint="l_hip_yaw" class="icub" ctrlrange="-37 37" forcerange="-37 37"/>
    <motor name="l_knee" joint="l_knee" class="icub" ctrlrange="-37 37" forcerange="-37 37"/>
    <motor name="l_ankle_pitch" joint="l_ankle_pitch" class="icub" ctrlrange="-37 37" forcerange="-37 37"/>
    <motor name="l_ankle_roll" joint="l_ankle_roll" class="icub" ctrlrange="-37 37" forcerange="-37 37"/>
  </actuator>
</mujoco>
