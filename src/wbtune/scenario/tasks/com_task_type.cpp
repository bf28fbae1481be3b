// Task type "com": the centre of mass on chosen world axes, held at its initial position.
#include "wbtune/control/com_task.hpp"
#include "wbtune/scenario/task_registry.hpp"

namespace wbtune::scenario {

namespace {

class ComTaskDefinition final : public TaskDefinition {
 public:
  explicit ComTaskDefinition(std::string axes) : axes_(std::move(axes)) {}

  BuiltTask add_to(const TaskSpec& spec, TaskBuildContext& ctx) const override {
    auto& task = ctx.controller.add_task(std::make_unique<control::ComTask>(ctx.robot, axes_, spec.kp, spec.kd));
    apply_weights(task, spec);
    task.set_reference(model::com_position(ctx.robot, ctx.data));
    return {&task, nullptr};
  }
  std::string controller_name() const override { return "com"; }

 private:
  std::string axes_;
};

}  // namespace

TaskType com_task_type() {
  return {"com", "the centre of mass on world axes (default xy), held at the initial one",
          [](const io::YamlMap& map, TaskSpec&) -> std::shared_ptr<const TaskDefinition> {
            return std::make_shared<ComTaskDefinition>(map.text_or("axes", "xy"));
          }};
}

}  // namespace wbtune::scenario
