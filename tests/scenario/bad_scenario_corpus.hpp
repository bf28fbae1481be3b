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

inline const std::vector<BadCase>& bad_scenario_corpus() {
  static const std::vector<BadCase> corpus{
      BadCase{"unknown_top_key", "name: obstacle_avoidance", "name: obstacle_avoidance\ncolour: blue", {"colour", "unknown key"}},
      BadCase{"unknown_task_key", "    kp: 20\n", "    kp: 20\n    kpp: 3\n", {"tasks[0]", "kpp"}},
      BadCase{"kp_not_a_number", "    kp: 20\n", "    kp: fast\n", {"tasks[0].kp", "fast", "number"}},
      BadCase{"kp_nan", "    kp: 20\n", "    kp: .nan\n", {"tasks[0].kp", "finite"}},
      BadCase{"kp_negative", "    kp: 20\n", "    kp: -20\n", {"tasks[0].kp", "> 0"}},
      BadCase{"missing_time_limit", "  time_limit: 10.0\n", "\n", {"termination", "time_limit"}},
      BadCase{"unknown_task_type", "    type: posture\n", "    type: gesture\n", {"tasks[1].type", "gesture", "joint_posture"}},
      BadCase{"missing_model_file", "icub_fixed.xml", "icub_missing.xml", {"robot.model", "icub_missing.xml", "not found"}},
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
      BadCase{"bo_nan_as_text", "data_driven: {factor: 4}", "data_driven: {factor: nan}", {"bo", "factor", "wrong type"}},
      BadCase{"bo_integer_out_of_range", "data_driven: {factor: 4}", "likelihood: {starts: 1e300}", {"likelihood.starts", "whole number", "1e+300"}},
      BadCase{"bo_integer_with_fraction", "data_driven: {factor: 4}", "likelihood: {starts: 4.5}", {"likelihood.starts", "whole number", "4.5"}},
      BadCase{"top_level_key_is_a_list", "name: obstacle_avoidance", "name: obstacle_avoidance\n[colour]: blue", {"a key must be a name", "a list"}},
      BadCase{"joint_weight_key_is_a_map", "    weight: 1.0e-4\n", "    weight: 1.0e-4\n    joint_weights: {{a: 1}: 2}\n", {"tasks[1]", "a key must be a name", "a mapping"}},
      BadCase{"model_name_too_long", "icub_fixed.xml", "aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa.xml", {"robot.model", "not found"}},
      BadCase{"surrogate_dims_not_whole", "surrogate_dims: [1, 0]", "surrogate_dims: [1e300, 0]", {"report.surrogate_dims", "whole numbers", "1e+300"}},
      BadCase{"unknown_goal_error", "termination:\n", "cost: {goal_error: nearest}\ntermination:\n", {"cost.goal_error", "nearest", "closest_so_far"}},
      BadCase{"surrogate_dims_beyond_omega", "surrogate_dims: [1, 0]", "surrogate_dims: [5, 0]", {"report.surrogate_dims", "5", "2 variables"}},
  };
  return corpus;
}

}  // namespace wbtune::scenario::testing
