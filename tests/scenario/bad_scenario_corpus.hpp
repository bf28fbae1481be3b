#pragma once
// The bad-scenario corpus: each case is the shipped obstacle scenario with one edit that makes
// it invalid, and the fragments its error message must contain besides the file name. The
// loader tests (test_scenario_loader.cpp) run every case; the fuzzer (tests/fuzz) starts
// from them.
#include <ostream>
#include <string>
#include <vector>

namespace wbtune::scenario::testing {

struct BadCase {
  const char* name;
  const char* from;
  const char* to;
  std::vector<std::string> expected;  // substrings of the message besides the file name
};

// gtest names the case by this (ctest lists it) instead of the struct's bytes.
inline void PrintTo(const BadCase& c, std::ostream* out) { *out << c.name; }

// Generated text for the size limits: `count` entries of `entry` joined by `separator`.
inline std::string repeated(const std::string& entry, int count, const std::string& separator) {
  std::string out;
  for (int i = 0; i < count; ++i) out += (i ? separator : std::string()) + entry;
  return out;
}
// The same with the entry's "#" replaced by the entry's index.
inline std::string numbered(const std::string& entry, int count) {
  std::string out;
  for (int i = 0; i < count; ++i) {
    std::string e = entry;
    e.replace(e.find('#'), 1, std::to_string(i));
    out += e;
  }
  return out;
}

inline const std::vector<BadCase>& bad_scenario_corpus() {
  // Kept alive for the corpus's const char* fields.
  static const std::string many_snapshots = "snapshot_times: [" + repeated("0.5", 51, ", ") + "]";
  static const std::string many_waypoints = "waypoints: [" + repeated("[0, 0, 0]", 1000, ", ") + ", [0, 0, 0.25]]";
  static const std::string many_tasks = "tasks:\n" + numbered("  - {name: t#, type: joint_posture, joints: [torso_pitch], kp: 1}\n", 99);
  static const std::string many_variables = "variables:\n" + repeated("    - {waypoint: 1, coordinates: [z]}\n", 21, "");
  static const std::string many_insertions = "insert_waypoints: [" + repeated("1.25", 101, ", ") + "]";
  static const std::string many_disturbances =
      "disturbances:\n" + repeated("  - {type: obstacle, body: obstacle, time: 1.0, relative_to_task: right_hand, offset: [0, 0, 0.12]}\n", 101, "");
  static const std::string many_joints = "joints: [" + repeated("torso_pitch", 1001, ", ") + "]";
  static const std::vector<BadCase> corpus{
      BadCase{"unknown_top_key", "name: obstacle_avoidance", "name: obstacle_avoidance\ncolour: blue", {"colour", "unknown key"}},
      BadCase{"unknown_task_key", "    kp: 20\n", "    kp: 20\n    kpp: 3\n", {"tasks[0]", "kpp"}},
      BadCase{"kp_not_a_number", "    kp: 20\n", "    kp: fast\n", {"tasks[0].kp", "fast", "number"}},
      BadCase{"kp_nan", "    kp: 20\n", "    kp: .nan\n", {"tasks[0].kp", "finite"}},
      BadCase{"kp_negative", "    kp: 20\n", "    kp: -20\n", {"tasks[0].kp", "> 0"}},
      BadCase{"missing_time_limit", "  time_limit: 10.0\n", "\n", {"termination", "time_limit"}},
      BadCase{"unknown_task_type", "    type: posture\n", "    type: gesture\n", {"tasks[1].type", "gesture", "joint_posture"}},
      BadCase{"missing_description_file", "icub_fixed.robot.yaml", "icub_missing.robot.yaml", {"robot.description", "icub_missing.robot.yaml", "not found"}},
      BadCase{"model_and_description", "  description: ", "  model: icub_fixed.xml\n  description: ", {"robot.model", "either robot.description or robot.model"}},
      BadCase{"description_is_a_model", "icub_fixed.robot.yaml", "icub_fixed.xml", {"robot.description", "icub_fixed.xml", "malformed YAML"}},
      BadCase{"non_increasing_times", "times: [0.0, 2.5]", "times: [2.5, 2.5]", {"times", "increase"}},
      BadCase{"wrong_times_count", "times: [0.0, 2.5]", "times: [0.0, 1.0, 2.5]", {"times", "expected 2"}},
      BadCase{"waypoint_row_size", "[0, 0, 0.25]]", "[0, 0.25]]", {"waypoints", "row 1"}},
      BadCase{"unknown_optimised_task", "  task: right_hand\n", "  task: left_foot\n", {"optimisation.task", "left_foot"}},
      BadCase{"optimised_task_without_trajectory", "  task: right_hand\n", "  task: posture\n", {"optimisation.task", "trajectory"}},
      BadCase{"unknown_coordinate", "coordinates: [z]", "coordinates: [w]", {"coordinates", "'w'"}},
      BadCase{"bad_bounds_rule", "    rule: min_max\n", "    rule: minmax\n", {"optimisation.bounds.rule", "minmax"}},
      BadCase{"negative_half_width", "    rule: min_max\n", "    rule: box\n    half_widths: [0.02, -1]\n", {"half_widths", "> 0"}},
      BadCase{"unknown_optimizer", "  optimizer: bo\n", "  optimizer: cmaes2\n", {"optimisation.optimizer", "cmaes2"}},
      BadCase{"max_trials_zero", "  max_trials: 30\n", "  max_trials: 0\n", {"max_trials", ">= 1"}},
      BadCase{"weight_modulation_out_of_range", "min: 0.01}", "min: 1.5}", {"weight_modulation.min", "[0, 1]"}},
      BadCase{"unknown_disturbance", "  - type: obstacle\n", "  - type: earthquake\n", {"disturbances[0].type", "earthquake"}},
      BadCase{"disturbance_unknown_task", "    relative_to_task: right_hand\n", "    relative_to_task: head\n", {"relative_to_task", "head"}},
      BadCase{"offset_size", "    offset: [0.0, 0.0, 0.12]", "    offset: [0.0, 0.12]", {"disturbances[0].offset", "expected 3"}},
      BadCase{"duplicate_task_name", "  - name: torso\n", "  - name: posture\n", {"posture", "used twice"}},
      BadCase{"inserted_waypoint_outside", "insert_waypoints: [1.25]", "insert_waypoints: [3.0]", {"optimisation", "3"}},
      BadCase{"waypoint_index_out_of_range", "{waypoint: 1, coordinates", "{waypoint: 7, coordinates", {"optimisation", "7"}},
      BadCase{"malformed_yaml", "tasks:\n", "tasks: [\n", {"malformed YAML"}},
      BadCase{"bo_unknown_setting", "data_driven: {factor: 4}", "data_driven: {factr: 4}", {"factr"}},
      // Found by reading the loader for the fuzzer's sake (tests/fuzz): each one crashed, hung,
      // threw something other than wbtune::Error or was undefined behaviour before.
      BadCase{"bo_alias_loop", "data_driven: {factor: 4}", "data_driven: &loop {factor: *loop}", {"bo", "nested"}},
      BadCase{"bo_alias_explosion", "    data_driven: {factor: 4}\n",
              "    data_driven: {factor: 4}\n    a0: &a0 [1, 1, 1, 1, 1, 1, 1, 1, 1, 1]\n    a1: &a1 [*a0, *a0, *a0, *a0, *a0, *a0, *a0, *a0, *a0, *a0]\n"
              "    a2: &a2 [*a1, *a1, *a1, *a1, *a1, *a1, *a1, *a1, *a1, *a1]\n    a3: &a3 [*a2, *a2, *a2, *a2, *a2, *a2, *a2, *a2, *a2, *a2]\n"
              "    a4: &a4 [*a3, *a3, *a3, *a3, *a3, *a3, *a3, *a3, *a3, *a3]\n    a5: &a5 [*a4, *a4, *a4, *a4, *a4, *a4, *a4, *a4, *a4, *a4]\n"
              "    a6: &a6 [*a5, *a5, *a5, *a5, *a5, *a5, *a5, *a5, *a5, *a5]\n    a7: &a7 [*a6, *a6, *a6, *a6, *a6, *a6, *a6, *a6, *a6, *a6]\n"
              "    a8: &a8 [*a7, *a7, *a7, *a7, *a7, *a7, *a7, *a7, *a7, *a7]\n",
              {"bo", "too large"}},
      BadCase{"bo_key_is_a_list", "data_driven: {factor: 4}", "data_driven: {[factor]: 4}", {"a key must be a name", "a list"}},
      // Found by the fuzzer: a settings key of bytes that are not UTF-8 is an unknown setting, not a crash.
      BadCase{"bo_key_not_utf8", "data_driven: {factor: 4}", "data_driven: {fact\xff\xfe: 4}", {"optimisation.bo", "data_driven"}},
      BadCase{"bo_nan_as_text", "data_driven: {factor: 4}", "data_driven: {factor: nan}", {"bo", "factor", "wrong type"}},
      BadCase{"bo_integer_out_of_range", "data_driven: {factor: 4}", "likelihood: {starts: 1e300}", {"likelihood.starts", "whole number", "1e+300"}},
      BadCase{"bo_integer_with_fraction", "data_driven: {factor: 4}", "likelihood: {starts: 4.5}", {"likelihood.starts", "whole number", "4.5"}},
      BadCase{"top_level_key_is_a_list", "name: obstacle_avoidance", "name: obstacle_avoidance\n[colour]: blue", {"a key must be a name", "a list"}},
      BadCase{"joint_weight_key_is_a_map", "    weight: 1.0e-4\n", "    weight: 1.0e-4\n    joint_weights: {{a: 1}: 2}\n", {"tasks[1]", "a key must be a name", "a mapping"}},
      BadCase{"model_name_too_long", "icub_fixed.robot.yaml", "aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa.xml", {"robot.description", "not found"}},
      BadCase{"surrogate_dims_not_whole", "surrogate_dims: [1, 0]", "surrogate_dims: [1e300, 0]", {"report.surrogate_dims", "whole numbers", "1e+300"}},
      BadCase{"unknown_goal_error", "termination:\n", "cost: {goal_error: nearest}\ntermination:\n", {"cost.goal_error", "nearest", "closest_so_far"}},
      BadCase{"surrogate_dims_beyond_omega", "surrogate_dims: [1, 0]", "surrogate_dims: [5, 0]", {"report.surrogate_dims", "5", "2 variables"}},
      // Issue 18: bounded resources (limits checked when the file is read).
      BadCase{"time_limit_too_long", "  time_limit: 10.0\n", "  time_limit: 1.0e9\n", {"termination.time_limit", "1000000000", "600 s"}},
      BadCase{"waypoint_time_too_long", "times: [0.0, 2.5]", "times: [0, 1.0e9]", {"trajectory.times", "1000000000", "600"}},
      BadCase{"grid_position_too_fine", "grid: {position: 0.03,", "grid: {position: 1.0e-9,", {"optimisation.grid", "values along z'", "coarser"}},
      BadCase{"grid_time_steps_too_many", "time_steps: 20}", "time_steps: 100000000}", {"optimisation.grid", "t'", "coarser"}},
      BadCase{"too_many_snapshots", "snapshot_times: [0.5, 1.0, 1.5, 2.5]", many_snapshots.c_str(), {"report.snapshot_times", "51 entries", "at most 50"}},
      BadCase{"too_many_waypoints", "waypoints: [[0, 0, 0], [0, 0, 0.25]]", many_waypoints.c_str(), {"trajectory.waypoints", "1001 entries", "at most 1000"}},
      BadCase{"too_many_tasks", "tasks:\n", many_tasks.c_str(), {"tasks", "102 entries", "at most 100"}},
      // Issue 18 item 12: a key given twice is an error naming both lines.
      BadCase{"duplicate_key", "  time_limit: 10.0\n", "  time_limit: 10.0\n  time_limit: 0.5\n", {"termination.time_limit", "duplicate key 'time_limit'", "first given at line"}},
      BadCase{"duplicate_top_level_key", "name: obstacle_avoidance", "name: obstacle_avoidance\nname: other", {"duplicate key 'name'", "first given at line 5"}},
      BadCase{"duplicate_bo_key", "data_driven: {factor: 4}", "data_driven: {factor: 4, factor: 8}", {"optimisation.bo", "duplicate key 'factor'"}},
      // Issue 18 item 15: contradictory keys.
      BadCase{"times_and_max_velocity", "      times: [0.0, 2.5]\n", "      times: [0.0, 2.5]\n      max_velocity: 0.2\n", {"max_velocity", "contradicts 'times'"}},
      BadCase{"contacts_on_fixed_base", "  description: ", "  contacts: soles\n  description: ", {"robot.contacts", "fixed base"}},
      // Issue 18 item 18: values the user wrote, within limits, printed as written.
      BadCase{"waypoint_1e308", "[0, 0, 0.25]]", "[0, 0, 1.0e308]]", {"trajectory.waypoints", "1e+308", "1000 m"}},
      BadCase{"half_widths_1e308", "    rule: min_max\n", "    rule: box\n    half_widths: [1.0e308, 1]\n", {"bounds.half_widths", "1e+308", "1000 m"}},
      // Issue 18 item 19: the controller has one com task and one posture task.
      BadCase{"second_com_task", "tasks:\n", "tasks:\n  - {name: balance_a, type: com, kp: 1}\n  - {name: balance_b, type: com, kp: 1}\n", {"tasks[1].type", "a second com task", "balance_a"}},
      // Issue 18 item 20: what the model path is, without opening it.
      BadCase{"model_is_a_directory", "models/icub_fixed.robot.yaml", "models", {"robot.description", "is a directory"}},
      BadCase{"model_is_a_device", "  description: ", "  description: /dev/null #", {"robot.description", "/dev/null", "is a device"}},
      // New bad inputs of kinds the issue did not list (issue 18, "try at least 30").
      BadCase{"control_period_tiny", "  period: 0.01", "  period: 1.0e-9", {"control.period", "1.0e-9", "[0.0001, 1]"}},
      BadCase{"control_period_huge", "  period: 0.01", "  period: 100", {"control.period", "'100'", "[0.0001, 1]"}},
      BadCase{"negative_waypoint_time", "times: [0.0, 2.5]", "times: [-1.0, 2.5]", {"trajectory.times", "-1", "outside [0, 600]"}},
      BadCase{"max_velocity_tiny", "      times: [0.0, 2.5]\n", "      max_velocity: 1.0e-9\n", {"max_velocity", "more than 600 s"}},
      BadCase{"modulated_axis_not_controlled", "    axes: xyz\n    kp: 20\n", "    axes: xy\n    kp: 20\n", {"weight_modulation.axis", "contradicts", "'xy'"}},
      BadCase{"snapshot_after_time_limit", "snapshot_times: [0.5, 1.0, 1.5, 2.5]", "snapshot_times: [0.5, 11.0]", {"report.snapshot_times", "11", "outside the trial"}},
      BadCase{"snapshot_negative", "snapshot_times: [0.5, 1.0, 1.5, 2.5]", "snapshot_times: [-0.5]", {"report.snapshot_times", "-0.5", "outside the trial"}},
      BadCase{"task_named_com_beside_com_task", "tasks:\n", "tasks:\n  - {name: com, type: joint_posture, joints: [torso_pitch], kp: 1}\n  - {name: balance, type: com, kp: 1}\n", {"task 'com'", "controller's name of the com task 'balance'"}},
      // Issue 14: the new disturbance types, each appended after the plate.
      BadCase{"push_unknown_body", "    offset: [0.0, 0.0, 0.12]             # plate centre 12 cm above the hand's start\n", "    offset: [0.0, 0.0, 0.12]             # plate centre 12 cm above the hand's start\n  - {type: push, body: r_forarm, force: [0, 0, -4], time: 1, duration: 1}\n", {"disturbances[1]", "no body 'r_forarm'", "r_forearm"}},
      BadCase{"push_negative_duration", "    offset: [0.0, 0.0, 0.12]             # plate centre 12 cm above the hand's start\n", "    offset: [0.0, 0.0, 0.12]             # plate centre 12 cm above the hand's start\n  - {type: push, body: r_forearm, force: [0, 0, -4], time: 1, duration: -1}\n", {"disturbances[1].duration", "-1"}},
      BadCase{"push_without_force_or_torque", "    offset: [0.0, 0.0, 0.12]             # plate centre 12 cm above the hand's start\n", "    offset: [0.0, 0.0, 0.12]             # plate centre 12 cm above the hand's start\n  - {type: push, body: r_forearm, time: 1, duration: 1}\n", {"disturbances[1]", "pushes with nothing"}},
      BadCase{"push_after_the_trial", "    offset: [0.0, 0.0, 0.12]             # plate centre 12 cm above the hand's start\n", "    offset: [0.0, 0.0, 0.12]             # plate centre 12 cm above the hand's start\n  - {type: push, body: r_forearm, force: [0, 0, -4], time: 20, duration: 1}\n", {"disturbances[1].time", "20", "outside the trial"}},
      BadCase{"push_force_huge", "    offset: [0.0, 0.0, 0.12]             # plate centre 12 cm above the hand's start\n", "    offset: [0.0, 0.0, 0.12]             # plate centre 12 cm above the hand's start\n  - {type: push, body: r_forearm, force: [1.0e9, 0, 0], time: 1, duration: 1}\n", {"disturbances[1].force", "1000000000 N", "limit of 100000 N"}},
      BadCase{"push_unknown_axes", "    offset: [0.0, 0.0, 0.12]             # plate centre 12 cm above the hand's start\n", "    offset: [0.0, 0.0, 0.12]             # plate centre 12 cm above the hand's start\n  - {type: push, body: r_forearm, force: [0, 0, -4], time: 1, duration: 1, axes: local}\n", {"disturbances[1].axes", "local", "world"}},
      BadCase{"model_error_mass_not_positive", "    offset: [0.0, 0.0, 0.12]             # plate centre 12 cm above the hand's start\n", "    offset: [0.0, 0.0, 0.12]             # plate centre 12 cm above the hand's start\n  - {type: model_error, bodies: [r_hand], mass_offset: -100}\n", {"disturbances[1]", "r_hand", "would become", "> 0"}},
      BadCase{"model_error_unknown_body", "    offset: [0.0, 0.0, 0.12]             # plate centre 12 cm above the hand's start\n", "    offset: [0.0, 0.0, 0.12]             # plate centre 12 cm above the hand's start\n  - {type: model_error, bodies: [r_hnd], mass_scale: 1.5}\n", {"disturbances[1]", "no body 'r_hnd'", "r_hand"}},
      BadCase{"model_error_changes_nothing", "    offset: [0.0, 0.0, 0.12]             # plate centre 12 cm above the hand's start\n", "    offset: [0.0, 0.0, 0.12]             # plate centre 12 cm above the hand's start\n  - {type: model_error}\n", {"disturbances[1]", "changes nothing"}},
      BadCase{"model_error_body_key_without_bodies", "    offset: [0.0, 0.0, 0.12]             # plate centre 12 cm above the hand's start\n", "    offset: [0.0, 0.0, 0.12]             # plate centre 12 cm above the hand's start\n  - {type: model_error, joints: [r_elbow], mass_scale: 2}\n", {"disturbances[1].mass_scale", "bodies"}},
      BadCase{"model_error_unknown_joint", "    offset: [0.0, 0.0, 0.12]             # plate centre 12 cm above the hand's start\n", "    offset: [0.0, 0.0, 0.12]             # plate centre 12 cm above the hand's start\n  - {type: model_error, joints: [r_elbw], damping: 0.1}\n", {"disturbances[1]", "no joint 'r_elbw'", "r_elbow"}},
      BadCase{"actuator_delay_longer_than_trial", "    offset: [0.0, 0.0, 0.12]             # plate centre 12 cm above the hand's start\n", "    offset: [0.0, 0.0, 0.12]             # plate centre 12 cm above the hand's start\n  - {type: actuator, joints: [r_elbow], delay: 2000}\n", {"disturbances[1].delay", "2000", "not shorter than the trial"}},
      BadCase{"actuator_on_unactuated_joint", "    offset: [0.0, 0.0, 0.12]             # plate centre 12 cm above the hand's start\n", "    offset: [0.0, 0.0, 0.12]             # plate centre 12 cm above the hand's start\n  - {type: actuator, joints: [r_elbw], torque_scale: 0.5}\n", {"disturbances[1]", "r_elbw", "not an actuated joint", "r_elbow"}},
      BadCase{"actuator_zero_torque_limit", "    offset: [0.0, 0.0, 0.12]             # plate centre 12 cm above the hand's start\n", "    offset: [0.0, 0.0, 0.12]             # plate centre 12 cm above the hand's start\n  - {type: actuator, joints: [r_elbow], torque_limit: 0}\n", {"disturbances[1].torque_limit", "0"}},
      BadCase{"actuator_nan_torque_limit", "    offset: [0.0, 0.0, 0.12]             # plate centre 12 cm above the hand's start\n", "    offset: [0.0, 0.0, 0.12]             # plate centre 12 cm above the hand's start\n  - {type: actuator, joints: [r_elbow], torque_limit: .nan}\n", {"disturbances[1].torque_limit", "finite"}},
      BadCase{"actuator_scale_above_one", "    offset: [0.0, 0.0, 0.12]             # plate centre 12 cm above the hand's start\n", "    offset: [0.0, 0.0, 0.12]             # plate centre 12 cm above the hand's start\n  - {type: actuator, joints: [r_elbow], torque_scale: 1.5}\n", {"disturbances[1].torque_scale", "1.5"}},
      BadCase{"actuator_changes_nothing", "    offset: [0.0, 0.0, 0.12]             # plate centre 12 cm above the hand's start\n", "    offset: [0.0, 0.0, 0.12]             # plate centre 12 cm above the hand's start\n  - {type: actuator, joints: [r_elbow]}\n", {"disturbances[1]", "changes nothing"}},
      BadCase{"second_posture_task", "tasks:\n", "tasks:\n  - {name: relax, type: posture, kp: 1}\n", {"a second posture task", "relax"}},
      BadCase{"task_offset_huge", "    offset: [0.05, 0.0, 0.0]", "    offset: [1.0e5, 0.0, 0.0]", {"tasks[0].offset", "100000", "1000 m"}},
      BadCase{"obstacle_offset_huge", "    offset: [0.0, 0.0, 0.12]", "    offset: [0.0, 0.0, 1.0e300]", {"disturbances[0].offset", "1e+300"}},
      BadCase{"too_many_variables", "variables:\n    - {waypoint: 1, coordinates: [z], time: true}\n", many_variables.c_str(), {"optimisation.variables", "21 entries", "at most 20"}},
      BadCase{"too_many_inserted_waypoints", "insert_waypoints: [1.25]", many_insertions.c_str(), {"insert_waypoints", "101 entries", "at most 100"}},
      BadCase{"too_many_disturbances", "disturbances:\n", many_disturbances.c_str(), {"disturbances", "at most 100"}},
      BadCase{"too_many_joints", "joints: [torso_pitch, torso_roll, torso_yaw]", many_joints.c_str(), {"tasks[2].joints", "1001 entries", "at most 1000"}},
      BadCase{"duplicate_joint_weight", "    weight: 1.0e-4\n", "    weight: 1.0e-4\n    joint_weights: {torso_pitch: 1, torso_pitch: 2}\n", {"joint_weights.torso_pitch", "duplicate key"}},
      BadCase{"max_trials_huge", "  max_trials: 30\n", "  max_trials: 1000000000\n", {"optimisation.max_trials", "100000"}},
      BadCase{"failure_cost_huge", "  time_limit: 10.0\n", "  time_limit: 10.0\n  failure_cost: 1.0e308\n", {"termination.failure_cost", "1.0e308", "1000000"}},
      BadCase{"cost_weight_huge", "termination:\n", "cost: {weights: {tracking: 1.0e308}}\ntermination:\n", {"cost.weights.tracking", "1.0e308", "1000000"}},
      BadCase{"cost_weight_negative", "termination:\n", "cost: {weights: {energy: -1}}\ntermination:\n", {"cost.weights.energy", "'-1'", "[0, 1000000]"}},
      BadCase{"duplicate_task_key", "    kp: 20\n", "    kp: 20\n    kp: 2000\n", {"tasks[0].kp", "duplicate key 'kp'"}},
  };
  return corpus;
}

}  // namespace wbtune::scenario::testing
