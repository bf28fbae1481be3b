// Task type "position": a point of a robot frame on chosen world axes, optionally driven along
// waypoints (the tasks the optimiser tunes).
#include "wbtune/common/text.hpp"
#include "wbtune/scenario/scenario_reading.hpp"
#include "wbtune/scenario/task_registry.hpp"

namespace wbtune::scenario {

namespace {

class PositionTaskDefinition final : public TaskDefinition {
 public:
  PositionTaskDefinition(std::string frame, Eigen::Vector3d offset, std::string axes)
      : frame_(std::move(frame)), offset_(offset), axes_(std::move(axes)) {}

  BuiltTask add_to(const TaskSpec& spec, TaskBuildContext& ctx) const override {
    auto& task = ctx.controller.add_task(
        std::make_unique<control::PositionTask>(ctx.robot, spec.name, frame_, offset_, axes_, spec.kp, spec.kd));
    apply_weights(task, spec);
    task.set_reference(model::point_position(ctx.robot, ctx.data, task.frame(), offset_));
    return {&task, &task};
  }

 private:
  std::string frame_;
  Eigen::Vector3d offset_;
  std::string axes_;
};

std::optional<WeightModulation> read_modulation(const io::YamlMap& task, const std::string& axes) {
  auto modulation = task.map_if("weight_modulation");
  if (!modulation) return std::nullopt;
  WeightModulation m;
  m.axis = axis_index(*modulation, "axis");
  m.min = modulation->number("min");
  if (m.min < 0 || m.min > 1) modulation->fail("min", "must lie in [0, 1], got " + number_text(m.min));
  if (axes.find(static_cast<char>('x' + m.axis)) == std::string::npos)
    modulation->fail("axis", "contradicts the task's axes '" + axes + "': the modulated axis is not controlled");
  modulation->reject_unknown_keys();
  return m;
}

}  // namespace

TaskType position_task_type() {
  return {"position", "a point of a frame on world axes, optionally along waypoints",
          [](const io::YamlMap& map, TaskSpec& spec) -> std::shared_ptr<const TaskDefinition> {
            const std::string frame = map.text("frame");
            const std::string axes = map.text_or("axes", "xyz");
            const Eigen::Vector3d offset = map.has("offset") ? read_position(map, "offset") : Eigen::Vector3d::Zero();
            if (auto trajectory = map.map_if("trajectory")) spec.trajectory = read_trajectory(*trajectory);
            spec.weight_modulation = read_modulation(map, axes);
            return std::make_shared<PositionTaskDefinition>(frame, offset, axes);
          }};
}

}  // namespace wbtune::scenario
