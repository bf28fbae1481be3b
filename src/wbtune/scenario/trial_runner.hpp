#pragma once
// Runs one trial of a scenario for a given omega, as a short sequence of named steps: the
// controller and a copy of the compiled scene, the disturbances' changes to them
// (disturbance.hpp), the reset to the scene keyframe, the tasks (trial_tasks.hpp), then the
// closed loop: tasks driven along their waypoints, disturbances acting, the logs streamed
// (trial_log.hpp) and the execution scored (trial_scoring.hpp) until the goal is reached, the
// time is up or the simulator ends the trial. Every trial starts from the same keyframe, so the
// same omega always gives the same trial. The constructor prepares one trial without running
// it, so that a frame, joint or body the robot or scene lacks is an error at load time.
// Tests force faults into a trial through scenario/fault_injection.hpp, not through this API.
#include "wbtune/control/whole_body_controller.hpp"
#include "wbtune/model/robot_model.hpp"
#include "wbtune/optimizers/optimizer.hpp"
#include "wbtune/scenario/scenario.hpp"
#include "wbtune/scenario/trial_log.hpp"
#include "wbtune/scenario/trial_outcome.hpp"
#include "wbtune/scenario/trial_reference.hpp"
#include "wbtune/scenario/trial_tasks.hpp"
#include "wbtune/simulation/scene.hpp"
#include "wbtune/simulation/simulator.hpp"
#include "wbtune/trajectory/optimizable_trajectory.hpp"

#include <Eigen/Core>

#include <functional>
#include <string>
#include <vector>

namespace wbtune::scenario {

struct FaultInjection;  // fault_injection.hpp

class TrialRunner {
 public:
  explicit TrialRunner(Scenario scenario);

  const Scenario& scenario() const { return scenario_; }
  const model::RobotModel& robot() const { return robot_; }
  // The optimised task's trajectory with the optimisation waypoints inserted and omega selected.
  const trajectory::OptimizableTrajectory& default_trajectory() const { return default_trajectory_; }
  Eigen::VectorXd default_omega() const { return default_trajectory_.omega(); }
  const trajectory::SearchBounds& bounds() const { return default_trajectory_.bounds(); }
  // What an optimiser of `identity` is built for on this scenario: its bounds, grid resolution,
  // variable names and nominal point (optimizers/optimizer.hpp).
  optimizers::OptimizerRequest optimizer_request(const optimizers::OptimizerIdentity& identity, std::uint64_t seed) const;
  Eigen::VectorXd grid_steps() const;
  std::vector<std::string> variable_names() const;
  std::vector<std::string> variable_units() const;
  // How the controller treats each sole contact at the initial state (eliminated or the general
  // path, and why), one line per contact; empty without contacts.
  const std::string& formulation_summary() const { return formulation_summary_; }

  // Throws Error for an omega of the wrong size, outside the bounds or with unordered times;
  // a failing simulation is an outcome, not an exception. `observe` sees every control step
  // that sent a command: the simulator's report and the controller's whole output
  // (benchmarks time the controller with it).
  using StepObserver = std::function<void(const simulation::StepReport&, const control::ControlOutput&)>;
  TrialOutcome run(const Eigen::VectorXd& omega, const TrialLogFiles& logs = {}, const StepObserver& observe = {}) const;

  // What the trial at omega asks of a program that runs it outside wbtune (trial_reference.hpp):
  // the trial is prepared as run() prepares it, not run. Throws Error as run() does for a bad omega.
  TrialReference reference(const Eigen::VectorXd& omega) const;

 private:
  // The tests' seam, declared and documented in fault_injection.hpp.
  friend TrialOutcome run_with_fault(const TrialRunner&, const Eigen::VectorXd&, const TrialLogFiles&,
                                     const FaultInjection&);
  // run() with `fault` (null: none) forced into the trial.
  TrialOutcome run_trial(const Eigen::VectorXd& omega, const TrialLogFiles& logs, const StepObserver& observe,
                         const FaultInjection* fault) const;
  void reject_an_optimizer_that_cannot_run() const;

  Scenario scenario_;
  model::RobotModel robot_;
  simulation::Scene scene_;  // compiled once; each trial simulates a copy
  trajectory::OptimizableTrajectory default_trajectory_;
  std::string formulation_summary_;
};

}  // namespace wbtune::scenario
