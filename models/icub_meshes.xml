<!-- Visual meshes of the iCub V2.5 (robotology/icub-models, CC BY-SA 4.0), decimated to
     0.25 of their triangles (273367 -> 68306) by scripts/make-icub-visuals.py. -->
<mujoco>
  <asset>
    <mesh name="root_link" file="meshes/icub/sim_sea_2-5_root_link_prt-binary.stl" scale="0.001 0.001 0.001"/>
    <mesh name="r_hip_1" file="meshes/icub/sim_sea_2-5_r_hip_1_prt-binary.stl" scale="0.001 0.001 0.001"/>
    <mesh name="r_hip_2" file="meshes/icub/sim_sea_2-5_r_hip_2_prt-binary.stl" scale="0.001 0.001 0.001"/>
    <mesh name="r_upper_thigh" file="meshes/icub/sim_sea_2-5_r_upper_thigh_prt-binary.stl" scale="0.001 0.001 0.001"/>
    <mesh name="r_thigh" file="meshes/icub/sim_sea_2-5_r_thigh_prt-binary.stl" scale="0.001 0.001 0.001"/>
    <mesh name="r_shank" file="meshes/icub/sim_sea_2-5_r_shank_prt-binary.stl" scale="0.001 0.001 0.001"/>
    <mesh name="r_ankle" file="meshes/icub/sim_sea_2-5_r_ankle_prt-binary.stl" scale="0.001 0.001 0.001"/>
    <mesh name="r_foot" file="meshes/icub/sim_sea_2-5_r_foot_prt-binary.stl" scale="0.001 0.001 0.001"/>
    <mesh name="r_sole" file="meshes/icub/sim_sea_2-5_r_sole_prt-binary.stl" scale="0.001 0.001 0.001"/>
    <mesh name="lap_belt_1" file="meshes/icub/sim_sea_2-5_lap_belt_1_prt-binary.stl" scale="0.001 0.001 0.001"/>
    <mesh name="lap_belt_2" file="meshes/icub/sim_sea_2-5_lap_belt_2_prt-binary.stl" scale="0.001 0.001 0.001"/>
    <mesh name="chest_bb" file="meshes/icub/sim_sea_2-5_chest_bb_prt-binary.stl" scale="0.001 0.001 0.001"/>
    <mesh name="neck_1" file="meshes/icub/sim_sea_2-5_neck_1_prt-binary.stl" scale="0.001 0.001 0.001"/>
    <mesh name="neck_2" file="meshes/icub/sim_sea_2-5_neck_2_prt-binary.stl" scale="0.001 0.001 0.001"/>
    <mesh name="head" file="meshes/icub/sim_sea_2-5_head_prt-binary.stl" scale="0.001 0.001 0.001"/>
    <mesh name="r_shoulder_1" file="meshes/icub/sim_sea_2-5_r_shoulder_1_prt-binary.stl" scale="0.001 0.001 0.001"/>
    <mesh name="r_shoulder_2" file="meshes/icub/sim_sea_2-5_r_shoulder_2_prt-binary.stl" scale="0.001 0.001 0.001"/>
    <mesh name="r_upper_arm" file="meshes/icub/sim_sea_2-5_r_upper_arm_prt-binary.stl" scale="0.001 0.001 0.001"/>
    <mesh name="r_elbow" file="meshes/icub/sim_sea_2-5_r_elbow_prt-binary.stl" scale="0.001 0.001 0.001"/>
    <mesh name="r_elbow_prosup" file="meshes/icub/sim_sea_2-5_r_elbow_prosup_prt-binary.stl" scale="0.001 0.001 0.001"/>
    <mesh name="r_forearm" file="meshes/icub/sim_sea_2-5_r_forearm_prt-binary.stl" scale="0.001 0.001 0.001"/>
    <mesh name="r_wrist_pitch" file="meshes/icub/sim_sea_2-5_r_wrist_pitch_prt-binary.stl" scale="0.001 0.001 0.001"/>
    <mesh name="r_hand" file="meshes/icub/sim_sea_2-5_r_hand_prt-binary.stl" scale="0.001 0.001 0.001"/>
    <mesh name="l_shoulder_1" file="meshes/icub/sim_sea_2-5_l_shoulder_1_prt-binary.stl" scale="0.001 0.001 0.001"/>
    <mesh name="l_shoulder_2" file="meshes/icub/sim_sea_2-5_l_shoulder_2_prt-binary.stl" scale="0.001 0.001 0.001"/>
    <mesh name="l_upper_arm" file="meshes/icub/sim_sea_2-5_l_upper_arm_prt-binary.stl" scale="0.001 0.001 0.001"/>
    <mesh name="l_elbow" file="meshes/icub/sim_sea_2-5_l_elbow_prt-binary.stl" scale="0.001 0.001 0.001"/>
    <mesh name="l_elbow_prosup" file="meshes/icub/sim_sea_2-5_l_elbow_prosup_prt-binary.stl" scale="0.001 0.001 0.001"/>
    <mesh name="l_forearm" file="meshes/icub/sim_sea_2-5_l_forearm_prt-binary.stl" scale="0.001 0.001 0.001"/>
    <mesh name="l_wrist_pitch" file="meshes/icub/sim_sea_2-5_l_wrist_pitch_prt-binary.stl" scale="0.001 0.001 0.001"/>
    <mesh name="l_hand" file="meshes/icub/sim_sea_2-5_l_hand_prt-binary.stl" scale="0.001 0.001 0.001"/>
    <mesh name="l_hip_1" file="meshes/icub/sim_sea_2-5_l_hip_1_prt-binary.stl" scale="0.001 0.001 0.001"/>
    <mesh name="l_hip_2" file="meshes/icub/sim_sea_2-5_l_hip_2_prt-binary.stl" scale="0.001 0.001 0.001"/>
    <mesh name="l_upper_thigh" file="meshes/icub/sim_sea_2-5_l_upper_thigh_prt-binary.stl" scale="0.001 0.001 0.001"/>
    <mesh name="l_thigh" file="meshes/icub/sim_sea_2-5_l_thigh_prt-binary.stl" scale="0.001 0.001 0.001"/>
    <mesh name="l_shank" file="meshes/icub/sim_sea_2-5_l_shank_prt-binary.stl" scale="0.001 0.001 0.001"/>
    <mesh name="l_ankle" file="meshes/icub/sim_sea_2-5_l_ankle_prt-binary.stl" scale="0.001 0.001 0.001"/>
    <mesh name="l_foot" file="meshes/icub/sim_sea_2-5_l_foot_prt-binary.stl" scale="0.001 0.001 0.001"/>
    <mesh name="l_sole" file="meshes/icub/sim_sea_2-5_l_sole_prt-binary.stl" scale="0.001 0.001 0.001"/>
  </asset>
</mujoco>
