// Task type "orientation": a frame's rotation about chosen world axes, held at its initial value.
#include "wbtune/control/orientation_task.hpp"
#include "wbtune/scenario/task_registry.hpp"

namespace wbtune::scenario {

namespace {

class OrientationTaskDefinition final : public TaskDefinition {
 public:
  OrientationTaskDefinition(std::string frame, std::string axes) : frame_(std::move(frame)), axes_(std::move(axes)) {}

  BuiltTask add_to(const TaskSpec& spec, TaskBuildContext& ctx) const override {
    auto& task = ctx.controller.add_task(
        std::make_unique<control::OrientationTask>(ctx.robot, spec.name, frame_, axes_, spec.kp, spec.kd));
    apply_weights(task, spec);
    task.set_reference(model::frame_pose(ctx.robot, ctx.data, ctx.robot.frame(frame_)).rotation);
    return {&task, nullptr};
  }

 private:
  std::string frame_;
  std::string axes_;
};

}  // namespace

TaskType orientation_task_type() {
  return {"orientation", "a frame's rotation about world axes, held at the initial one",
          [](const io::YamlMap& map, TaskSpec&) -> std::shared_ptr<const TaskDefinition> {
            return std::make_shared<OrientationTaskDefinition>(map.text("frame"), map.text_or("axes", "xyz"));
          }};
}

}  // namespace wbtune::scenario
