#include "wbtune/scenario/disturbances/obstacle.hpp"

#include "wbtune/common/trial_log_columns.hpp"
#include "wbtune/scenario/disturbance_registry.hpp"
#include "wbtune/scenario/disturbances/scene_names.hpp"
#include "wbtune/scenario/scenario_reading.hpp"

namespace wbtune::scenario {

namespace {

class PlacedObstacle final : public ActiveDisturbance {
 public:
  PlacedObstacle(std::string body, int mocap, Eigen::Vector3d position, double time)
      : body_(std::move(body)), mocap_(mocap), position_(position), time_(time) {}

  void before_control(double t, mjData& scene_data) override {
    if (placed_ || t < time_) return;
    for (int k = 0; k < 3; ++k) scene_data.mocap_pos[3 * mocap_ + k] = position_(k);
    placed_ = true;
  }
  std::vector<std::string> qpos_log_columns() const override {
    return {trial_log::mocap_column(body_, 0), trial_log::mocap_column(body_, 1), trial_log::mocap_column(body_, 2)};
  }
  void append_qpos_log_values(const mjData& scene_data, std::vector<double>& values) const override {
    for (int k = 0; k < 3; ++k) values.push_back(scene_data.mocap_pos[3 * mocap_ + k]);
  }

 private:
  std::string body_;
  int mocap_;
  Eigen::Vector3d position_;
  double time_;
  bool placed_ = false;
};

}  // namespace

std::unique_ptr<ActiveDisturbance> ObstacleSpec::start(const TrialStart& trial) const {
  return at_disturbance(*this, [&]() -> std::unique_ptr<ActiveDisturbance> {
    const mjModel& scene = *trial.sim.scene_model();
    const int id = scene_body_id(scene, body);
    const int mocap = scene.body_mocapid[id];
    if (mocap < 0) throw Error("body '" + body + "' of the scene is not a mocap body (an obstacle is teleported into place)");
    return std::make_unique<PlacedObstacle>(body, mocap, trial.task_starts.at(task) + offset, time);
  });
}

DisturbanceType obstacle_disturbance_type() {
  return {"obstacle", "a mocap body teleported into place at a time, relative to a task's start point",
          [](const io::YamlMap& d, const Scenario& s) -> std::unique_ptr<DisturbanceSpec> {
            auto o = std::make_unique<ObstacleSpec>();
            o->body = d.text("body");
            o->time = d.number("time");
            if (o->time < 0) d.fail("time", "must be >= 0");
            o->task = d.text("relative_to_task");
            require_trajectory_task(d, "relative_to_task", o->task, s);
            o->offset = read_position(d, "offset");
            return o;
          }};
}

}  // namespace wbtune::scenario
