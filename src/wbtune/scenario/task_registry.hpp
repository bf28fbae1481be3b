#pragma once
// The task types a scenario can use, registered in one list (task_registry.cpp). A type reads
// its own keys of a task's YAML block and returns the definition that adds the task to a
// controller (task_spec.hpp). Adding a type: one file in tasks/ and one line in the list.
#include "wbtune/scenario/task_spec.hpp"
#include "wbtune/io/yaml_map.hpp"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace wbtune::scenario {

struct TaskType {
  std::string name;     // the value of `type:` in a task block
  std::string summary;  // one line for documentation and messages
  // Reads the type's keys of `map` (the common ones are read already) into `spec` (e.g. its
  // trajectory) and returns its definition. Throws Error via map.fail.
  std::function<std::shared_ptr<const TaskDefinition>(const io::YamlMap& map, TaskSpec& spec)> read;
};

const std::vector<TaskType>& task_types();
std::vector<std::string> task_type_names();

// One task block: the common keys (name, type, kp, kd, weight), then the type's own; rejects
// keys nobody read.
TaskSpec read_task(const io::YamlMap& map);

// Sets the spec's weight (one value, or one per task row) on a task just built; throws Error
// for another count. Every definition calls it before any weight of its own (joint weights).
void apply_weights(control::Task& task, const TaskSpec& spec);

}  // namespace wbtune::scenario
