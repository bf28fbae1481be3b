#include "wbtune/scenario/trial_runner.hpp"

#include "wbtune/optimizers/optimizer_registry.hpp"

#include "wbtune/bo/settings.hpp"
#include "wbtune/common/stop_request.hpp"
#include "wbtune/common/text.hpp"
#include "wbtune/control/whole_body_controller.hpp"
#include "wbtune/model/kinematics.hpp"
#include "wbtune/scenario/fault_injection.hpp"
#include "wbtune/scenario/trial_scoring.hpp"
#include "wbtune/simulation/simulator.hpp"
#include "wbtune/simulation/whole_body_control_law.hpp"

#include <algorithm>
#include <chrono>
#include <memory>

namespace wbtune::scenario {

namespace {

// Rethrows a module's error with the scenario file in front, so the user knows where to look.
template <class F>
auto in_scenario(const Scenario& s, const std::string& section, F&& f) {
  try {
    return f();
  } catch (const Error& e) {
    throw Error(s.file + ": " + section + ": " + e.what());
  }
}

trajectory::OptimizableTrajectory make_optimisable(const Scenario& s) {
  return in_scenario(s, "optimisation", [&] {
    const TaskSpec& task = s.task(s.optimisation.task);
    trajectory::OptimizableTrajectory traj(make_trajectory(*task.trajectory, task.name));
    for (double t : s.optimisation.insert_times) traj.insert_waypoint(t);
    for (const VariableSelection& v : s.optimisation.variables) traj.select(v.waypoint, v.coordinates, v.time);
    trajectory::SearchBounds bounds = s.optimisation.bounds == OptimizationSpec::Bounds::MinMax
                                          ? traj.min_max_bounds(s.optimisation.min_max)
                                          : traj.box_bounds(s.optimisation.half_widths);
    traj.set_bounds(std::move(bounds));
    return traj;
  });
}

// The controller, the simulation and the tasks of one trial, reset to the scenario's keyframe
// and ready to run; the disturbances have changed what they change and started.
class PreparedTrial {
 public:
  PreparedTrial(const Scenario& s, const model::RobotModel& robot, const simulation::Scene& scene,
                const trajectory::WaypointTrajectory& optimised)
      : controller(robot), control_law(controller), sim(scene, control_law, simulator_settings(s)) {
    limit_torques(s, robot);
    TrialPreparation preparation{robot, sim, controller};
    for (const auto& d : s.disturbances.all()) d->prepare(preparation);
    if (robot.description().collisions == model::RobotDescription::Collisions::EnvironmentOnly)
      sim.restrict_robot_collisions_to_environment();
    in_scenario(s, "robot.keyframe", [&] {
      reset_to_initial_state(s, robot);
      return 0;
    });
    start_time = sim.time();
    initial = sim.robot_state();
    build_tasks(s, robot, optimised);
    const TrialStart start{sim, start_time, tasks->starts()};
    for (const auto& d : s.disturbances.all())
      if (auto active = d->start(start)) disturbances.push_back(std::move(active));
  }

  control::WholeBodyController controller;
  simulation::WholeBodyControlLaw control_law;  // the controller as the simulator steps it
  simulation::Simulator sim;
  double start_time = 0.0;
  control::RobotState initial;
  std::unique_ptr<TrialTasks> tasks;
  std::vector<std::unique_ptr<ActiveDisturbance>> disturbances;

 private:
  static simulation::SimulatorSettings simulator_settings(const Scenario& s) {
    simulation::SimulatorSettings settings;
    settings.control_period = s.control_period;
    settings.fall_height = s.termination.fall_height;
    settings.fall_tilt = s.termination.fall_tilt;
    return settings;
  }

  // The scenario's keyframe, else the description's: its keyframe (which the scene must have
  // too) or its initial posture on top of the scene's qpos0.
  void reset_to_initial_state(const Scenario& s, const model::RobotModel& robot) {
    const model::RobotDescription& d = robot.description();
    if (!s.keyframe.empty() || !d.keyframe.empty()) {
      sim.reset(s.keyframe.empty() ? d.keyframe : s.keyframe);
      return;
    }
    sim.reset();
    if (d.initial_posture.empty()) return;
    control::RobotState state = sim.robot_state();
    for (const auto& [joint, value] : d.initial_posture) state.qpos[robot.joint_qpos(joint)] = value;
    sim.set_robot_state(state);
  }

  // The scenario's symmetric torque limit, within the model's own.
  void limit_torques(const Scenario& s, const model::RobotModel& robot) {
    if (!s.torque_limit) return;
    const Eigen::VectorXd limit = Eigen::VectorXd::Constant(robot.nu(), *s.torque_limit);
    controller.set_torque_limits((-limit).cwiseMax(robot.torque_lower()), limit.cwiseMin(robot.torque_upper()));
  }

  // Every task with its reference at the initial state, then the sole contacts.
  void build_tasks(const Scenario& s, const model::RobotModel& robot, const trajectory::WaypointTrajectory& optimised) {
    model::RobotData data(robot);
    model::set_state(robot, data, initial.qpos, initial.qvel);
    model::update(robot, data);
    TaskBuildContext context{robot, data, initial.qpos, controller};
    tasks = std::make_unique<TrialTasks>(s, context, optimised);
    if (s.contacts) {
      control::ContactParameters contact;
      contact.friction = s.friction;
      controller.add_sole_contacts(contact);
    }
  }
};

model::RobotModel load_robot(const Scenario& s) {
  if (s.robot_description.empty())
    return in_scenario(s, "robot.model", [&] { return model::RobotModel::load(s.robot_model); });
  return in_scenario(s, "robot.description", [&] {
    return s.described_robot ? model::RobotModel::load_description(*s.described_robot)
                             : model::RobotModel::load_description(s.robot_description);
  });
}

// Robot parts touching each other at the start are a model or posture error, never physics to
// optimise around: the controller does not know about them.
void reject_self_contacts(const Scenario& s, const simulation::Simulator& sim) {
  const std::vector<std::string> pairs = sim.robot_self_contacts();
  if (pairs.empty()) return;
  throw Error(s.file + ": robot: " + std::to_string(pairs.size()) + " self-contact" + (pairs.size() == 1 ? "" : "s") +
              " at the initial posture" + (s.keyframe.empty() ? "" : " (keyframe '" + s.keyframe + "')") + ": " +
              joined(std::vector<std::string>(pairs.begin(), pairs.begin() + std::min<std::size_t>(pairs.size(), 8))) +
              (pairs.size() > 8 ? ", ..." : "") +
              "; move the posture apart, exclude the pairs in the model (<contact><exclude>), or give the robot "
              "description `collisions: environment`");
}

}  // namespace

TrialRunner::TrialRunner(Scenario scenario)
    : scenario_(std::move(scenario)),
      robot_(load_robot(scenario_)),
      scene_(in_scenario(scenario_, "robot.scene", [&] { return simulation::load_scene(scenario_.scene); })),
      default_trajectory_(make_optimisable(scenario_)) {
  if (scenario_.contacts && !robot_.floating_base())
    throw Error(scenario_.file + ": robot.contacts: 'soles' contradicts the robot model " + scenario_.robot_model +
                ", which has a fixed base (no free joint): a fixed robot stands on no soles; use contacts: none");
  // One trial prepared, not run: names the robot or scene lack are errors now, not at trial 1.
  PreparedTrial check(scenario_, robot_, scene_, default_trajectory_.trajectory());
  reject_self_contacts(scenario_, check.sim);
  formulation_summary_ = check.controller.formulation_summary();
  reject_an_optimizer_that_cannot_run();
  const int dimension = static_cast<int>(default_trajectory_.omega().size());
  for (int d : scenario_.report.surrogate_dims)
    if (d >= dimension)
      throw Error(scenario_.file + ": report.surrogate_dims: omega index " + std::to_string(d) + " does not exist (omega has " +
                  std::to_string(dimension) + " variables, indices 0 to " + std::to_string(dimension - 1) + ")");
}

// The scenario's own optimiser must be able to run on it (the paper's grid beyond ~8 variables
// cannot): checked now, at load time, through the registry.
void TrialRunner::reject_an_optimizer_that_cannot_run() const {
  try {
    optimizers::check_optimizer_fits(optimizer_request(optimizers::identify_optimizer(scenario_.optimisation.optimizer), 1));
  } catch (const Error& e) {
    throw Error(scenario_.file + ": " + e.what());
  }
}

optimizers::OptimizerRequest TrialRunner::optimizer_request(const optimizers::OptimizerIdentity& identity, std::uint64_t seed) const {
  optimizers::OptimizerRequest request;
  request.identity = identity;
  request.lower = bounds().lower;
  request.upper = bounds().upper;
  request.grid_steps = grid_steps();
  request.variable_names = variable_names();
  request.default_point = default_omega();
  request.seed = seed;
  request.robot_can_fall = robot_.floating_base();
  return request;
}

Eigen::VectorXd TrialRunner::grid_steps() const {
  return default_trajectory_.grid_resolution(scenario_.optimisation.grid);
}

std::vector<std::string> TrialRunner::variable_names() const {
  std::vector<std::string> names;
  for (const auto& v : default_trajectory_.variables()) names.push_back(v.name);
  return names;
}

std::vector<std::string> TrialRunner::variable_units() const {
  std::vector<std::string> units;
  for (const auto& v : default_trajectory_.variables())
    units.push_back(v.kind == trajectory::VariableKind::Time ? "s" : v.kind == trajectory::VariableKind::Joint ? "rad" : "m");
  return units;
}

namespace {

// The mocap bodies where the disturbances put them at each control time: each disturbance's
// before_control on the prepared trial's scene data (a copy of its own, never stepped).
void sample_mocap(PreparedTrial& trial, TrialReference& r) {
  const mjModel& m = *trial.sim.scene_model();
  mjData& d = *trial.sim.scene_data();
  const std::vector<double> times = r.control_times();
  r.mocap_series.resize(static_cast<Eigen::Index>(times.size()), 3 * m.nmocap);
  for (std::size_t k = 0; k < times.size(); ++k) {
    for (const auto& disturbance : trial.disturbances) disturbance->before_control(times[k], d);
    for (int i = 0; i < 3 * m.nmocap; ++i) r.mocap_series(static_cast<Eigen::Index>(k), i) = d.mocap_pos[i];
  }
}

}  // namespace

TrialReference TrialRunner::reference(const Eigen::VectorXd& omega) const {
  trajectory::OptimizableTrajectory optimised = default_trajectory_;
  optimised.set_omega(omega);
  PreparedTrial trial(scenario_, robot_, scene_, optimised.trajectory());
  TrialReference r;
  r.omega = omega;
  r.omega_names = variable_names();
  r.omega_units = variable_units();
  r.torque_joints = robot_.actuated_joint_names();
  r.geometry = scoring_geometry(*trial.tasks);
  r.control_period = scenario_.control_period;
  r.time_limit = scenario_.termination.time_limit;
  r.goal_tolerance = scenario_.termination.goal_tolerance;
  r.fall_height = scenario_.termination.fall_height;
  r.fall_tilt = scenario_.termination.fall_tilt;
  r.floating_base = robot_.floating_base();
  for (const DrivenTask& d : trial.tasks->driven())
    r.driven.push_back({d.spec->name, d.task->frame().name, d.task->offset(), d.task->axes(), d.origin, d.trajectory,
                        &d == &trial.tasks->scored(), &d == &trial.tasks->goal_task()});
  for (const TaskSpec& spec : scenario_.tasks)
    if (!spec.trajectory) r.held.push_back({spec.name, spec.type});
  const mjModel& m = *trial.sim.scene_model();
  const mjData& d = *trial.sim.scene_data();
  r.scene_file = scenario_.scene;
  r.qpos_names = qpos_names(&m);
  r.start_qpos.assign(d.qpos, d.qpos + m.nq);
  for (int b = 0; b < m.nbody; ++b)
    if (const int k = m.body_mocapid[b]; k >= 0) {
      const char* name = mj_id2name(&m, mjOBJ_BODY, b);
      r.start_mocap.emplace_back(name ? name : "body" + std::to_string(b), Eigen::Vector3d(d.mocap_pos[3 * k], d.mocap_pos[3 * k + 1], d.mocap_pos[3 * k + 2]));
    }
  sample_mocap(trial, r);
  return r;
}

TrialOutcome TrialRunner::run(const Eigen::VectorXd& omega, const TrialLogFiles& logs, const StepObserver& observe) const {
  return run_trial(omega, logs, observe, nullptr);
}

TrialOutcome TrialRunner::run_trial(const Eigen::VectorXd& omega, const TrialLogFiles& logs, const StepObserver& observe,
                                    const FaultInjection* fault) const {
  const auto wall_start = std::chrono::steady_clock::now();
  TrialOutcome outcome;
  outcome.omega = omega;
  trajectory::OptimizableTrajectory optimised = default_trajectory_;
  optimised.set_omega(omega);

  PreparedTrial trial(scenario_, robot_, scene_, optimised.trajectory());
  FaultInjector injector(fault ? *fault : FaultInjection{}, robot_, trial.sim, trial.controller);
  mjData& scene_data = *trial.sim.scene_data();
  TrialLog log(logs, robot_, trial.controller, *trial.sim.scene_model(), trial.disturbances);
  TrialScoring scoring(scenario_, scoring_geometry(*trial.tasks));

  const auto before_control = [&](double time) {
    const double t = time - trial.start_time;
    trial.tasks->drive(t);
    for (const auto& d : trial.disturbances) d->before_control(t, scene_data);
    log.write_qpos(t, scene_data);
    injector.before_control(t);
  };
  const auto after_step = [&](const simulation::StepReport& report) {
    if (stop_requested()) {  // honoured within one control period
      outcome.interrupted = true;
      return false;
    }
    // A step that failed before its physics (non-finite state, controller exception) sent no
    // new command: its `command` (and the controller's output) is still the previous step's,
    // already scored.
    if (!report.command || (report.status != simulation::StepStatus::Ok && report.physics_steps == 0)) return false;
    const control::ControlOutput& c = *trial.control_law.last_output();
    if (observe) observe(report, c);
    const double t = c.time - trial.start_time;
    scoring.add_step(t, c, *trial.tasks);
    const control::PositionTask& scored = *trial.tasks->scored().task;
    log.write_step(t, scored.reference_position(), scored.position(), scoring.goal_error(), c);
    log.write_executed_step(t, scored.position(), trial.tasks->goal_task().task->position(), c,
                            report.status == simulation::StepStatus::Fallen);
    if (log.failed() || report.status != simulation::StepStatus::Ok) return false;
    return !scoring.goal_reached();
  };

  const simulation::StepReport& last = trial.sim.run(scenario_.termination.time_limit, before_control, after_step);
  log.close();  // throws Error naming the file and the reason
  scoring.finish(simulator_end(last, scene_data), last.status == simulation::StepStatus::Fallen, outcome);
  outcome.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return outcome;
}

}  // namespace wbtune::scenario
