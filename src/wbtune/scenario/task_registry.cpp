#include "wbtune/scenario/task_registry.hpp"

#include "wbtune/common/text.hpp"

namespace wbtune::scenario {

// Each defined in its own file of tasks/.
TaskType position_task_type();
TaskType orientation_task_type();
TaskType com_task_type();
TaskType posture_task_type();
TaskType joint_posture_task_type();

const std::vector<TaskType>& task_types() {
  static const std::vector<TaskType> types{position_task_type(), orientation_task_type(), com_task_type(),
                                           posture_task_type(), joint_posture_task_type()};
  return types;
}

std::vector<std::string> task_type_names() {
  std::vector<std::string> names;
  for (const TaskType& t : task_types()) names.push_back(t.name);
  return names;
}

TaskSpec read_task(const io::YamlMap& map) {
  TaskSpec task;
  task.name = map.text("name");
  task.type = map.choice("type", task_type_names());
  task.kp = map.positive("kp");
  task.kd = map.has("kd") ? map.number("kd") : -1.0;
  if (map.has("kd") && task.kd < 0) map.fail("kd", "must be >= 0");
  task.weights = map.has("weight") ? map.vector("weight") : Eigen::VectorXd::Ones(1);
  for (Eigen::Index i = 0; i < task.weights.size(); ++i)
    if (task.weights(i) < 0) map.fail("weight", "weights must be >= 0, got " + number_text(task.weights(i)));
  for (const TaskType& type : task_types())
    if (type.name == task.type) task.definition = type.read(map, task);
  map.reject_unknown_keys();
  return task;
}

void apply_weights(control::Task& task, const TaskSpec& spec) {
  if (spec.weights.size() == 1) {
    task.set_weight(spec.weights(0));
  } else if (spec.weights.size() == task.dimension()) {
    task.set_weights(spec.weights);
  } else {
    throw Error("weight: has " + std::to_string(spec.weights.size()) + " values; expected 1 or " +
                std::to_string(task.dimension()) + " (one per task row)");
  }
}

}  // namespace wbtune::scenario
