# Example trial programs (docs/external-trials.md): joint_pd_robot runs a trial with a
# controller of its own (joint PD through inverse kinematics) in a MuJoCo simulation of its own.
add_executable(joint_pd_robot joint_pd_robot.cpp)
target_link_libraries(joint_pd_robot PRIVATE mujoco::mujoco Eigen3::Eigen nlohmann_json::nlohmann_json)
set_target_properties(joint_pd_robot PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/examples)
