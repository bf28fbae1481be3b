// Task type "joint_posture": named joints held at a given reference (default: the initial
// posture).
#include "wbtune/control/posture_task.hpp"
#include "wbtune/scenario/scenario_limits.hpp"
#include "wbtune/scenario/task_registry.hpp"

namespace wbtune::scenario {

namespace {

class JointPostureTaskDefinition final : public TaskDefinition {
 public:
  JointPostureTaskDefinition(std::vector<std::string> joints, Eigen::VectorXd reference)
      : joints_(std::move(joints)), reference_(std::move(reference)) {}

  BuiltTask add_to(const TaskSpec& spec, TaskBuildContext& ctx) const override {
    auto& task = ctx.controller.add_task(std::make_unique<control::PostureTask>(ctx.robot, spec.name, joints_, spec.kp, spec.kd));
    apply_weights(task, spec);
    if (reference_.size())
      task.set_reference(reference_);
    else
      task.set_reference_from_qpos(ctx.initial_qpos);
    return {&task, nullptr};
  }

 private:
  std::vector<std::string> joints_;
  Eigen::VectorXd reference_;  // empty: the initial posture
};

}  // namespace

TaskType joint_posture_task_type() {
  return {"joint_posture", "named joints at a reference (default: the initial posture)",
          [](const io::YamlMap& map, TaskSpec&) -> std::shared_ptr<const TaskDefinition> {
            map.limit_entries("joints", limits::kMaxNamedJoints, "a task names each joint once");
            std::vector<std::string> joints = map.texts("joints");
            Eigen::VectorXd reference;
            if (map.has("reference")) reference = map.vector("reference", static_cast<int>(joints.size()));
            return std::make_shared<JointPostureTaskDefinition>(std::move(joints), std::move(reference));
          }};
}

}  // namespace wbtune::scenario
