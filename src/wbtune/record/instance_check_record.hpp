#pragma once
// The outcome of one instance check of the sample-efficiency benchmark
// (evaluation/instance_check.hpp) and the instances.jsonl line that records it: the type a
// worker returns for a check item (as text, to_line) and the benchmark writes and, with
// --reuse-checks, reads back.
//
// The JSON form of a check (keys sorted): instance, valid, reason, nominal_success,
// nominal_goal_error_m, nominal_failure (null: the nominal rollout ended normally),
// grid_points, trials, success_omega (null: none succeeded), wall_s.
// An instances.jsonl line is that object with two more keys: parameters (what the instance
// drew, instance_parameters.hpp) and check_key (the text of a CheckKey, which identifies the
// check for reuse, evaluation/check_cache.hpp).
// Reading is strict: a missing field or a value of the wrong type is an Error naming the source
// (file and line, or the work item) and the field. The one fallback: a line written before
// check keys were recorded has none (nullopt).
#include "wbtune/record/instance_parameters.hpp"

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <optional>
#include <string>

namespace wbtune::record {

struct InstanceCheck {
  int instance = 0;
  bool valid = false;
  std::string reason;                     // why it was dropped, or how it passed
  bool nominal_success = false;
  double nominal_goal_error = 0.0;        // m
  std::string nominal_failure;            // empty, or why the nominal rollout ended abnormally
  int grid_points = 0;                    // levels^dimension, or the number of witnesses
  int trials = 0;                         // rollouts the check ran (the nominal one included)
  std::optional<Eigen::VectorXd> success_omega;  // the first grid point that succeeded
  double wall_s = 0.0;
};

nlohmann::json to_json(const InstanceCheck& check);
// `where` names the source for messages; throws Error naming it and the field.
InstanceCheck instance_check_from_json(const nlohmann::json& j, const std::string& where);
// The check as one line of compact JSON text (a check item's result), and read back.
std::string to_text(const InstanceCheck& check);
InstanceCheck instance_check_from_text(const std::string& text, const std::string& where);

// What a check depends on, so that a later run may reuse it (evaluation/check_cache.hpp).
// Written as the text of the JSON object {fnv1a, levels, parameters, scenario_file} (keys
// sorted), the check_key string of an instances.jsonl line.
struct CheckKey {
  std::string scenario_file;
  std::string fnv1a;  // of the scenario file's bytes, lower-case hex
  InstanceParameters parameters;
  int levels = 0;     // grid levels of the check (0: the family's witnesses)

  bool operator==(const CheckKey&) const = default;
};

std::string to_text(const CheckKey& key);
CheckKey check_key_from_text(const std::string& text, const std::string& where);

// One line of instances.jsonl.
struct InstanceLine {
  InstanceCheck check;
  InstanceParameters parameters;
  std::optional<CheckKey> check_key;  // nullopt: a line written before keys were recorded
};

nlohmann::json to_json(const InstanceLine& line);
InstanceLine instance_line_from_json(const nlohmann::json& j, const std::string& where);
// The line's text (compact JSON, no newline), and read back; `where` is e.g. "FILE line 3".
std::string to_text(const InstanceLine& line);
InstanceLine instance_line_from_text(const std::string& text, const std::string& where);

}  // namespace wbtune::record
