#include "wbtune/scenario/trial_runner.hpp"

#include "wbtune/bo/grid.hpp"
#include "wbtune/common/stop_request.hpp"
#include "wbtune/control/com_task.hpp"
#include "wbtune/control/orientation_task.hpp"
#include "wbtune/control/position_task.hpp"
#include "wbtune/control/posture_task.hpp"
#include "wbtune/control/whole_body_controller.hpp"
#include "wbtune/model/kinematics.hpp"
#include "wbtune/scenario/checked_file.hpp"
#include "wbtune/simulation/simulator.hpp"
#include "wbtune/trajectory/waypoint_timing.hpp"

#include <chrono>
#include <cmath>
#include <fstream>
#include <memory>
#include <numbers>
#include <optional>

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

trajectory::OptimisableTrajectory make_optimisable(const Scenario& s) {
  return in_scenario(s, "optimisation", [&] {
    const TaskSpec& task = s.task(s.optimisation.task);
    trajectory::OptimisableTrajectory traj(make_trajectory(*task.trajectory, task.name));
    for (double t : s.optimisation.insert_times) traj.insert_waypoint(t);
    for (const VariableSelection& v : s.optimisation.variables) traj.select(v.waypoint, v.coordinates, v.time);
    trajectory::SearchBounds bounds = s.optimisation.bounds == OptimisationSpec::Bounds::MinMax
                                          ? traj.min_max_bounds(s.optimisation.min_max)
                                          : traj.box_bounds(s.optimisation.half_widths);
    traj.set_bounds(std::move(bounds));
    return traj;
  });
}

// Weight factor of WeightModulation at trial time t.
double modulation_factor(const WeightModulation& m, const trajectory::WaypointTrajectory& traj, double t) {
  const Eigen::VectorXd& times = traj.times();
  if (t <= times(0) || t >= times(times.size() - 1)) return 1.0;
  Eigen::Index k = 0;
  while (t > times(k + 1)) ++k;
  const double s = (t - times(k)) / (times(k + 1) - times(k));
  const double bump = std::sin(std::numbers::pi * s);
  return 1.0 - (1.0 - m.min) * bump * bump;
}

void apply_weights(control::Task& task, const TaskSpec& spec, const Scenario& s) {
  in_scenario(s, "tasks." + spec.name + ".weight", [&] {
    if (spec.weights.size() == 1) {
      task.set_weight(spec.weights(0));
    } else if (spec.weights.size() == task.dimension()) {
      task.set_weights(spec.weights);
    } else {
      throw Error("has " + std::to_string(spec.weights.size()) + " values; expected 1 or " +
                  std::to_string(task.dimension()) + " (one per task row)");
    }
    return 0;
  });
}

Eigen::Vector3d select_axes(const Eigen::Vector3d& v, const std::vector<int>& axes) {
  Eigen::Vector3d out = Eigen::Vector3d::Zero();
  for (int a : axes) out(a) = v(a);
  return out;
}

// Column names of a scene's qpos (hinge/slide: joint name; free: name_x..name_qz; ball: name_qw..).
std::vector<std::string> qpos_names(const mjModel* m) {
  std::vector<std::string> names(static_cast<std::size_t>(m->nq));
  for (int j = 0; j < m->njnt; ++j) {
    const char* raw = mj_id2name(m, mjOBJ_JOINT, j);
    const std::string name = raw ? raw : "joint" + std::to_string(j);
    const int adr = m->jnt_qposadr[j];
    const auto set = [&](int k, const std::string& suffix) { names[static_cast<std::size_t>(adr + k)] = name + suffix; };
    switch (m->jnt_type[j]) {
      case mjJNT_FREE:
        for (int k = 0; k < 7; ++k) set(k, std::vector<std::string>{"_x", "_y", "_z", "_qw", "_qx", "_qy", "_qz"}[k]);
        break;
      case mjJNT_BALL:
        for (int k = 0; k < 4; ++k) set(k, std::vector<std::string>{"_qw", "_qx", "_qy", "_qz"}[k]);
        break;
      default:
        set(0, "");
    }
  }
  return names;
}

// MuJoCo's own words for the warnings raised since the trial's reset (the simulator only
// gives their numbers).
std::string mujoco_warnings(const mjData* d) {
  std::string text;
  for (int i = 0; i < mjNWARNING; ++i)
    if (d->warning[i].number > 0) text += std::string(" [") + mju_warningText(i, d->warning[i].lastinfo) + "]";
  return text;
}


}  // namespace

trajectory::WaypointTrajectory make_trajectory(const TrajectorySpec& spec, const std::string& task_name) {
  try {
    Eigen::VectorXd times = spec.times.size() ? spec.times : trajectory::times_from_max_speed(spec.points, spec.max_velocity);
    return trajectory::WaypointTrajectory(times, spec.points, {"x", "y", "z"});
  } catch (const Error& e) {
    throw Error("task '" + task_name + "' trajectory: " + e.what());
  }
}

TrialRunner::TrialRunner(Scenario scenario)
    : scenario_(std::move(scenario)),
      robot_(in_scenario(scenario_, "robot.model", [&] { return model::RobotModel::load(scenario_.robot_model); })),
      scene_(in_scenario(scenario_, "robot.scene", [&] { return simulation::load_scene(scenario_.scene); })),
      default_trajectory_(make_optimisable(scenario_)) {
  if (scenario_.contacts && !robot_.floating_base())
    throw Error(scenario_.file + ": robot.contacts: 'soles' contradicts the robot model " + scenario_.robot_model +
                ", which has a fixed base (no free joint): a fixed robot stands on no soles; use contacts: none");
  // The optimiser's grid, checked against its budget before anything is allocated.
  const Eigen::VectorXd extent = bounds().upper - bounds().lower;
  const std::string grid_problem = bo::grid_budget_problem(bo::grid_values(extent, grid_steps()), variable_names());
  if (!grid_problem.empty()) throw Error(scenario_.file + ": optimisation.grid: " + grid_problem);
  const int dimension = static_cast<int>(default_trajectory_.omega().size());
  for (int d : scenario_.report.surrogate_dims)
    if (d >= dimension)
      throw Error(scenario_.file + ": report.surrogate_dims: omega index " + std::to_string(d) + " does not exist (omega has " +
                  std::to_string(dimension) + " variables, indices 0 to " + std::to_string(dimension - 1) + ")");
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

TrialOutcome TrialRunner::run(const Eigen::VectorXd& omega, const TrialLogFiles& logs, const FaultInjection& fault) const {
  const auto wall_start = std::chrono::steady_clock::now();
  const Scenario& s = scenario_;
  TrialOutcome outcome;
  outcome.omega = omega;

  trajectory::OptimisableTrajectory optimised = default_trajectory_;
  optimised.set_omega(omega);

  control::WholeBodyController controller(robot_);
  if (s.torque_limit) {
    const Eigen::VectorXd limit = Eigen::VectorXd::Constant(robot_.nu(), *s.torque_limit);
    controller.set_torque_limits((-limit).cwiseMax(robot_.torque_lower()), limit.cwiseMin(robot_.torque_upper()));
  }
  simulation::SimulatorSettings sim_settings;
  sim_settings.control_period = s.control_period;
  sim_settings.fall_height = s.termination.fall_height;
  sim_settings.fall_tilt = s.termination.fall_tilt;
  simulation::Simulator sim(scene_, controller, sim_settings);
  mjModel* scene = sim.mutable_scene_model();
  for (const PayloadSpec& p : s.payloads) {
    const int body = in_scenario(s, "disturbances", [&] { return sim.scene_body(p.body); });
    const double scale = p.mass / scene->body_mass[body];
    scene->body_mass[body] = p.mass;
    for (int k = 0; k < 3; ++k) scene->body_inertia[3 * body + k] *= scale;
    if (p.known_to_controller)
      in_scenario(s, "disturbances: payload '" + p.body + "'", [&] {
        // One known force per payload body, so that several payloads add up.
        const mjtNum* g = robot_.mj()->opt.gravity;
        controller.set_known_force("payload " + p.body, p.frame, p.offset, p.modelled_mass * Eigen::Vector3d(g[0], g[1], g[2]));
        return 0;
      });
  }
  in_scenario(s, "robot.keyframe", [&] {
    sim.reset(s.keyframe);
    return 0;
  });
  const double t0 = sim.time();
  const control::RobotState initial = sim.robot_state();
  FaultInjector injector(fault, robot_, sim, controller);

  model::RobotData data(robot_);
  model::set_state(robot_, data, initial.qpos, initial.qvel);
  model::update(robot_, data);

  // Tasks, with their references at the initial state; trajectory tasks are driven below.
  struct Driven {
    control::PositionTask* task;
    const TaskSpec* spec;
    trajectory::WaypointTrajectory trajectory;
    Eigen::Vector3d origin;  // added to relative waypoints
    Eigen::VectorXd base_weights;
  };
  std::vector<Driven> driven;
  const Driven* scored = nullptr;
  const Driven* goal_task = nullptr;
  for (const TaskSpec& spec : s.tasks) {
    in_scenario(s, "tasks." + spec.name, [&] {
      switch (spec.type) {
        case TaskType::Position: {
          auto& task = controller.add_task(
              std::make_unique<control::PositionTask>(robot_, spec.name, spec.frame, spec.offset, spec.axes, spec.kp, spec.kd));
          apply_weights(task, spec, s);
          const Eigen::Vector3d start = model::point_position(robot_, data, task.frame(), spec.offset);
          task.set_reference(start);
          if (spec.trajectory) {
            const bool optimised_task = spec.name == s.optimisation.task;
            driven.push_back({&task, &spec, optimised_task ? optimised.trajectory() : make_trajectory(*spec.trajectory, spec.name),
                              spec.trajectory->absolute ? Eigen::Vector3d::Zero() : start, task.weights()});
          }
          break;
        }
        case TaskType::Orientation: {
          auto& task = controller.add_task(
              std::make_unique<control::OrientationTask>(robot_, spec.name, spec.frame, spec.axes, spec.kp, spec.kd));
          apply_weights(task, spec, s);
          task.set_reference(model::frame_pose(robot_, data, robot_.frame(spec.frame)).rotation);
          break;
        }
        case TaskType::Com: {
          auto& task = controller.add_task(std::make_unique<control::ComTask>(robot_, spec.axes, spec.kp, spec.kd));
          apply_weights(task, spec, s);
          task.set_reference(model::com_position(robot_, data));
          break;
        }
        case TaskType::Posture: {
          auto& task = controller.add_task(control::make_full_posture_task(robot_, spec.kp, spec.kd));
          apply_weights(task, spec, s);
          for (const auto& [joint, weight] : spec.joint_weights) task.set_joint_weight(joint, weight);
          task.set_reference_from_qpos(initial.qpos);
          break;
        }
        case TaskType::JointPosture: {
          auto& task = controller.add_task(
              std::make_unique<control::PostureTask>(robot_, spec.name, spec.joints, spec.kp, spec.kd));
          apply_weights(task, spec, s);
          if (spec.joint_reference.size())
            task.set_reference(spec.joint_reference);
          else
            task.set_reference_from_qpos(initial.qpos);
          break;
        }
      }
      return 0;
    });
  }
  // Pointers into `driven` are taken only once it stops growing.
  for (const Driven& d : driven) {
    if (d.spec->name == s.optimisation.task) scored = &d;
    if (d.spec->name == s.termination.task) goal_task = &d;
  }
  if (s.contacts) {
    control::ContactParameters contact;
    contact.friction = s.friction;
    controller.add_sole_contacts(contact);
  }

  // Disturbances: mocap bodies teleported at their time.
  struct Placement {
    int mocap;
    Eigen::Vector3d position;
    double time;
    bool placed = false;
    std::string body;
  };
  std::vector<Placement> placements;
  for (const ObstacleSpec& o : s.obstacles) {
    const int body = in_scenario(s, "disturbances", [&] { return sim.scene_body(o.body); });
    const int mocap = scene->body_mocapid[body];
    if (mocap < 0) throw Error(s.file + ": disturbances: body '" + o.body + "' of the scene is not a mocap body");
    Eigen::Vector3d origin = Eigen::Vector3d::Zero();
    for (const Driven& d : driven)
      if (d.spec->name == o.task) origin = d.origin;
    placements.push_back({mocap, origin + o.offset, o.time, false, o.body});
  }

  // Goals: the last waypoint of the task that decides success, and of the task that is scored.
  const auto final_point = [](const Driven& d) -> Eigen::Vector3d {
    return d.origin + Eigen::Vector3d(d.trajectory.points().bottomRows(1).transpose());
  };
  const Eigen::Vector3d goal = final_point(*goal_task);
  outcome.goal = goal;
  const Eigen::Vector3d scored_goal = final_point(*scored);
  const double goal_time = scored->trajectory.end_time();
  cost::CostAccumulator accumulator(goal_time, s.cost.goal_error);

  // The logs are checked as they are written: a write that fails (a full disk) ends the trial
  // at once and the run with an Error naming the file and the reason.
  std::optional<CheckedFile> series_file, qpos_file;
  if (!logs.series_csv.empty()) {
    series_file.emplace(logs.series_csv, CheckedFile::Mode::Truncate);
    std::ostream& series = series_file->stream();
    series << "t,ref_x,ref_y,ref_z,act_x,act_y,act_z,goal_err";
    for (const auto& joint : robot_.actuated_joint_names()) series << ",tau_" << joint;
    for (const auto& task : controller.tasks()) series << ",err_" << task->name();
    series << "\n";
  }
  if (!logs.qpos_csv.empty()) {
    qpos_file.emplace(logs.qpos_csv, CheckedFile::Mode::Truncate);
    std::ostream& qpos_log = qpos_file->stream();
    qpos_log << "t";
    for (const auto& name : qpos_names(scene)) qpos_log << "," << name;
    for (const Placement& p : placements) qpos_log << ",mocap_" << p.body << "_x,mocap_" << p.body << "_y,mocap_" << p.body << "_z";
    qpos_log << "\n";
  }
  mjData* scene_data = sim.scene_data();
  const auto log_qpos = [&](double t) {
    if (!qpos_file) return;
    std::ostream& qpos_log = qpos_file->stream();
    qpos_log << t;
    for (int i = 0; i < scene->nq; ++i) qpos_log << "," << scene_data->qpos[i];
    for (const Placement& p : placements)
      for (int k = 0; k < 3; ++k) qpos_log << "," << scene_data->mocap_pos[3 * p.mocap + k];
    qpos_log << "\n";
  };

  const auto before_control = [&](double time) {
    const double t = time - t0;
    for (Driven& d : driven) {
      const trajectory::TrajectorySample ref = d.trajectory.sample(t);
      d.task->set_reference(d.origin + ref.position, ref.velocity, ref.acceleration);
      if (d.spec->weight_modulation) {
        const WeightModulation& m = *d.spec->weight_modulation;
        const Eigen::Index row = std::find(d.task->axes().begin(), d.task->axes().end(), m.axis) - d.task->axes().begin();
        if (row < static_cast<Eigen::Index>(d.task->axes().size()))
          d.task->set_axis_weight(m.axis, d.base_weights(row) * modulation_factor(m, d.trajectory, t));
      }
    }
    for (Placement& p : placements)
      if (!p.placed && t >= p.time) {
        for (int k = 0; k < 3; ++k) scene_data->mocap_pos[3 * p.mocap + k] = p.position(k);
        p.placed = true;
      }
    log_qpos(t);
    injector.before_control(t);
  };

  bool reached = false;
  std::string first_degraded;  // when and why the controller first left its full QP
  const auto after_step = [&](const simulation::StepReport& report) {
    if (stop_requested()) {  // honoured within one control period
      outcome.interrupted = true;
      return false;
    }
    // A step that failed before its physics (non-finite state, controller exception) sent no
    // new command: its `control` is still the previous step's, already scored.
    if (!report.control || (report.status != simulation::StepStatus::Ok && report.physics_steps == 0)) return false;
    const control::ControlOutput& c = *report.control;
    const double t = c.time - t0;
    if (c.mode != control::ControlMode::Optimal) {
      if (outcome.degraded_steps++ == 0) first_degraded = "first at t = " + std::to_string(t) + " s: " + c.message;
    }
    const std::vector<int>& axes = scored->task->axes();
    const Eigen::Vector3d actual = scored->task->position();
    const Eigen::Vector3d reference = scored->task->reference_position();
    accumulator.add_step(t, select_axes(reference, axes), select_axes(actual, axes), select_axes(scored_goal, axes), c.tau);
    const Eigen::Vector3d goal_actual = goal_task->task->position();
    outcome.goal_error = select_axes(goal - goal_actual, goal_task->task->axes()).norm();
    outcome.sim_time = t;
    if (series_file) {
      std::ostream& series = series_file->stream();
      series << t << "," << reference(0) << "," << reference(1) << "," << reference(2) << "," << actual(0) << ","
             << actual(1) << "," << actual(2) << "," << outcome.goal_error;
      for (Eigen::Index i = 0; i < c.tau.size(); ++i) series << "," << c.tau(i);
      for (const auto& task : c.tasks) series << "," << task.error.norm();
      series << "\n";
    }
    if ((series_file && series_file->failed()) || (qpos_file && qpos_file->failed())) return false;
    if (report.status != simulation::StepStatus::Ok) return false;
    // A trial lasts at least one control period, so that eq. 11's time average exists even when
    // the goal is within tolerance from the start.
    reached = outcome.goal_error <= s.termination.goal_tolerance && accumulator.sums().duration > 0.0;
    return !reached;
  };

  const simulation::StepReport& last = sim.run(s.termination.time_limit, before_control, after_step);
  outcome.sums = accumulator.sums();
  if (series_file) series_file->close();  // throws Error naming the file and the reason
  if (qpos_file) qpos_file->close();
  if (last.status != simulation::StepStatus::Ok) {
    outcome.failure = simulation::to_string(last.status) + (last.message.empty() ? "" : ": " + last.message);
    outcome.fell = last.status == simulation::StepStatus::Fallen;
    if (last.status == simulation::StepStatus::MujocoWarning) outcome.failure += mujoco_warnings(sim.scene_data());
  } else if (outcome.degraded_steps > 0) {
    // The softened QP (or the safe fallback) broke a hard constraint of the task — a joint
    // limit, a contact — to keep going: the execution goes on to be scored, but it cannot
    // count as a success. Measured: the shipped scenarios' successful trials never need it.
    outcome.failure = "qp_failure: the controller could not solve its full QP at " + std::to_string(outcome.degraded_steps) +
                      " of " + std::to_string(outcome.sums.steps) + " control steps, " + first_degraded;
  }
  outcome.success = reached && outcome.failure.empty() && !outcome.interrupted;
  outcome.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return outcome;
}

}  // namespace wbtune::scenario
