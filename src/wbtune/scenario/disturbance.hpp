#pragma once
// A disturbance of a scenario: something the nominal trajectories do not account for (an
// obstacle, an unmodelled payload, a push, a wrong model, a weak actuator). A DisturbanceSpec is
// what the YAML says; it is checked against the robot and scene once (check), changes the
// simulated scene or the controller before each trial's reset (prepare), and may act during the
// trial through an ActiveDisturbance (start) and through perturbations it registers with the
// trial's simulator (simulation/perturbation.hpp: hooks on the torque path and on the external
// forces, which the simulator runs without knowing what they do). Types are registered in
// disturbance_registry.cpp; each lives in disturbances/ with its reader and its mechanics.
// Several disturbances of a scenario combine: each is applied in file order.
#include "wbtune/control/whole_body_controller.hpp"
#include "wbtune/model/robot_model.hpp"
#include "wbtune/simulation/simulator.hpp"

#include <mujoco/mujoco.h>

#include <Eigen/Core>

#include <map>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

namespace wbtune::scenario {

struct Scenario;

// What check() sees: the scenario, the controller's robot model and the compiled scene.
struct DisturbanceCheck {
  const Scenario& scenario;
  const model::RobotModel& robot;
  const mjModel& scene;
};

// What prepare() may change: the trial's own copy of the scene (before its reset) and the
// controller, with the robot model the controller uses.
struct TrialPreparation {
  const model::RobotModel& robot;
  simulation::Simulator& sim;
  control::WholeBodyController& controller;
};

// What start() sees once the trial is reset and its tasks are built.
struct TrialStart {
  simulation::Simulator& sim;
  double start_time;  // simulation time of trial time 0
  const std::map<std::string, Eigen::Vector3d>& task_starts;  // trajectory task -> its point at t = 0
};

// A disturbance acting during one trial.
class ActiveDisturbance {
 public:
  virtual ~ActiveDisturbance() = default;
  // Before every control step, at trial time t.
  virtual void before_control(double t, mjData& scene_data) = 0;
  // Extra columns of the trial's qpos log (names from trial_log_columns.hpp), and their values.
  virtual std::vector<std::string> qpos_log_columns() const { return {}; }
  virtual void append_qpos_log_values(const mjData& /*scene_data*/, std::vector<double>& /*values*/) const {}
};

class DisturbanceSpec {
 public:
  virtual ~DisturbanceSpec() = default;
  virtual std::unique_ptr<DisturbanceSpec> clone() const = 0;
  virtual std::string type() const = 0;
  // Throws Error (prefixed with `where`) for names the robot or scene lacks, or values they
  // make impossible (a mass that would not be positive).
  virtual void check(const DisturbanceCheck& /*context*/) const {}
  virtual void prepare(TrialPreparation& /*trial*/) const {}
  // Null when the disturbance does nothing during the trial.
  virtual std::unique_ptr<ActiveDisturbance> start(const TrialStart& /*trial*/) const { return nullptr; }

  std::string where;  // "FILE:LINE: disturbances[i]: ", for errors found after reading
};

// The disturbances of a scenario, copied deeply with it (problem families edit the copies).
class DisturbanceList {
 public:
  DisturbanceList() = default;
  DisturbanceList(const DisturbanceList& other) { *this = other; }
  DisturbanceList& operator=(const DisturbanceList& other) {
    if (this == &other) return *this;
    items_.clear();
    for (const auto& d : other.items_) items_.push_back(d->clone());
    return *this;
  }
  DisturbanceList(DisturbanceList&&) noexcept = default;
  DisturbanceList& operator=(DisturbanceList&&) noexcept = default;

  void add(std::unique_ptr<DisturbanceSpec> d) { items_.push_back(std::move(d)); }
  std::size_t size() const { return items_.size(); }
  bool empty() const { return items_.empty(); }
  const std::vector<std::unique_ptr<DisturbanceSpec>>& all() const { return items_; }

  // Those of one type, in file order, for code that edits them (problem families, tests).
  template <class T>
  std::vector<T*> of_type() {
    static_assert(std::is_base_of_v<DisturbanceSpec, T>);
    std::vector<T*> found;
    for (auto& d : items_)
      if (auto* t = dynamic_cast<T*>(d.get())) found.push_back(t);
    return found;
  }
  template <class T>
  std::vector<const T*> of_type() const {
    std::vector<const T*> found;
    for (const auto& d : items_)
      if (const auto* t = dynamic_cast<const T*>(d.get())) found.push_back(t);
    return found;
  }
  // Removes those of one type.
  template <class T>
  void remove_type() {
    std::erase_if(items_, [](const auto& d) { return dynamic_cast<const T*>(d.get()) != nullptr; });
  }

 private:
  std::vector<std::unique_ptr<DisturbanceSpec>> items_;
};

}  // namespace wbtune::scenario
