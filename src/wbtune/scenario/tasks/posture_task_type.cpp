// Task type "posture": every actuated joint held at the initial posture, with optional
// per-joint weights.
#include "wbtune/control/posture_task.hpp"
#include "wbtune/scenario/task_registry.hpp"

namespace wbtune::scenario {

namespace {

class PostureTaskDefinition final : public TaskDefinition {
 public:
  explicit PostureTaskDefinition(std::vector<std::pair<std::string, double>> joint_weights)
      : joint_weights_(std::move(joint_weights)) {}

  BuiltTask add_to(const TaskSpec& spec, TaskBuildContext& ctx) const override {
    auto& task = ctx.controller.add_task(control::make_full_posture_task(ctx.robot, spec.kp, spec.kd));
    apply_weights(task, spec);
    for (const auto& [joint, weight] : joint_weights_) task.set_joint_weight(joint, weight);
    task.set_reference_from_qpos(ctx.initial_qpos);
    return {&task, nullptr};
  }
  std::string controller_name() const override { return "posture"; }

 private:
  std::vector<std::pair<std::string, double>> joint_weights_;
};

}  // namespace

TaskType posture_task_type() {
  return {"posture", "all actuated joints at the initial posture (joint_weights: per joint)",
          [](const io::YamlMap& map, TaskSpec&) -> std::shared_ptr<const TaskDefinition> {
            std::vector<std::pair<std::string, double>> weights;
            if (map.has("joint_weights")) weights = map.named_numbers("joint_weights");
            return std::make_shared<PostureTaskDefinition>(std::move(weights));
          }};
}

}  // namespace wbtune::scenario
