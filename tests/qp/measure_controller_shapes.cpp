// Prints the shapes of the QPs the whole-body controller builds over scenarios' nominal trials
// and how many of their constraints are active: the figures behind controller_qp_shapes() in
// src/wbtune/qp/random_qp.cpp (run by hand after changing the formulation, not a test).
//
//   build/tests/qp/qp_measure_controller_shapes [--explicit] scenarios/heavy_weight.yaml ...
//
// --explicit turns settings.reduce_contact_chains off for the scenarios after it. The trial is
// set up as scenario::TrialRunner sets up its own (robot, torque limits, disturbances, the
// scene keyframe, tasks, soles), which keeps its controller to itself; every control step's QP
// (WholeBodyController::last_problem) is solved once more, cold, to count its active sides.
#include "wbtune/control/whole_body_controller.hpp"
#include "wbtune/model/kinematics.hpp"
#include "wbtune/qp/active_set_solver.hpp"
#include "wbtune/scenario/disturbance.hpp"
#include "wbtune/scenario/scenario_loader.hpp"
#include "wbtune/scenario/trial_tasks.hpp"
#include "wbtune/simulation/scene.hpp"
#include "wbtune/simulation/simulator.hpp"
#include "wbtune/trajectory/optimisable_trajectory.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace {

using namespace wbtune;

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

double mean(const std::vector<double>& v) {
  double sum = 0.0;
  for (double x : v) sum += x;
  return v.empty() ? NAN : sum / static_cast<double>(v.size());
}

// What one trial's QPs looked like.
struct Figures {
  std::map<std::string, int> shapes;  // "n .. eq .. rows .." -> steps
  std::vector<double> active, active_rows, active_bounds, cold_iterations, controller_iterations, direct;
  std::vector<double> condition, reduced_condition;  // of H; of H on the null space of A_eq
  int steps = 0, not_optimal = 0;
};

std::string shape_of(const qp::QpProblem& p, control::Variant variant) {
  int two = 0, one = 0, bounded = 0;
  for (Eigen::Index i = 0; i < p.C.rows(); ++i) {
    const bool lower = std::isfinite(p.c_lower[i]), upper = std::isfinite(p.c_upper[i]);
    two += lower && upper;
    one += lower != upper;
  }
  for (Eigen::Index i = 0; i < p.variables(); ++i) bounded += std::isfinite(p.x_lower[i]) || std::isfinite(p.x_upper[i]);
  char text[200];
  std::snprintf(text, sizeof text, "%d variables, %d equalities, %d rows (%d two-sided, %d one-sided), %d bounded, %s",
                p.variables(), static_cast<int>(p.A_eq.rows()), static_cast<int>(p.C.rows()), two, one, bounded,
                variant == control::Variant::Reduced ? "reduced" : variant == control::Variant::Explicit ? "explicit"
                                                                                                         : "softened");
  return text;
}

double condition_of(const Eigen::MatrixXd& H) {
  const Eigen::VectorXd e = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(H, Eigen::EigenvaluesOnly).eigenvalues();
  return e.maxCoeff() / e.minCoeff();
}

// One control step's QP: its shape, a cold solve's active sides, and (every 10th step) the
// conditioning of H.
void observe(const qp::QpProblem& p, const control::ControlOutput& out, Figures& f) {
  ++f.steps;
  ++f.shapes[shape_of(p, out.formulation)];
  if (out.mode != control::ControlMode::Optimal) ++f.not_optimal;
  f.controller_iterations.push_back(out.qp_iterations);
  f.direct.push_back(out.qp_direct_warm_start);
  qp::ActiveSetSettings settings;
  settings.warm_start = false;
  const qp::QpResult r = qp::ActiveSetSolver(settings).solve(p);
  if (r.status == qp::QpStatus::Optimal) {
    int rows = 0, bounds = 0;
    for (Eigen::Index i = 0; i < r.y_in.size(); ++i) rows += r.y_in[i] != 0.0;
    for (Eigen::Index i = 0; i < r.y_x.size(); ++i) bounds += r.y_x[i] != 0.0;
    f.active.push_back(rows + bounds);
    f.active_rows.push_back(rows);
    f.active_bounds.push_back(bounds);
    f.cold_iterations.push_back(r.iterations);
  }
  if (f.steps % 10 != 1) return;
  f.condition.push_back(condition_of(p.H));
  if (p.A_eq.rows() == 0) {
    f.reduced_condition.push_back(f.condition.back());
    return;
  }
  const Eigen::MatrixXd Z = Eigen::FullPivLU<Eigen::MatrixXd>(p.A_eq).kernel();
  f.reduced_condition.push_back(condition_of(Z.transpose() * p.H * Z));
}

// The nominal trial of `file`, every control step observed.
Figures run_nominal_trial(const std::string& file, bool reduced, std::string& summary) {
  const scenario::Scenario s = scenario::load_scenario(file);
  const model::RobotModel robot = s.described_robot ? model::RobotModel::load_description(*s.described_robot)
                                                    : model::RobotModel::load_description(s.robot_description);
  const simulation::Scene scene = simulation::load_scene(s.scene);
  const scenario::TaskSpec& task = s.task(s.optimisation.task);
  trajectory::OptimisableTrajectory trajectory(scenario::make_trajectory(*task.trajectory, task.name));
  for (double t : s.optimisation.insert_times) trajectory.insert_waypoint(t);
  control::ControllerSettings settings;
  settings.reduce_contact_chains = reduced;
  control::WholeBodyController controller(robot, settings);
  simulation::SimulatorSettings sim_settings;
  sim_settings.control_period = s.control_period;
  sim_settings.fall_height = s.termination.fall_height;
  sim_settings.fall_tilt = s.termination.fall_tilt;
  simulation::Simulator sim(scene, controller, sim_settings);
  if (s.torque_limit) {
    const Eigen::VectorXd limit = Eigen::VectorXd::Constant(robot.nu(), *s.torque_limit);
    controller.set_torque_limits((-limit).cwiseMax(robot.torque_lower()), limit.cwiseMin(robot.torque_upper()));
  }
  scenario::TrialPreparation preparation{robot, sim, controller};
  for (const auto& d : s.disturbances.all()) d->prepare(preparation);
  if (robot.description().collisions == model::RobotDescription::Collisions::EnvironmentOnly)
    sim.restrict_robot_collisions_to_environment();
  sim.reset(s.keyframe.empty() ? robot.description().keyframe : s.keyframe);
  const double start_time = sim.time();
  const control::RobotState initial = sim.robot_state();
  model::RobotData data(robot);
  model::set_state(robot, data, initial.qpos, initial.qvel);
  model::update(robot, data);
  scenario::TaskBuildContext context{robot, data, initial.qpos, controller};
  scenario::TrialTasks tasks(s, context, trajectory.trajectory());
  if (s.contacts) {
    control::ContactParameters contact;
    contact.friction = s.friction;
    controller.add_sole_contacts(contact);
  }
  std::vector<std::unique_ptr<scenario::ActiveDisturbance>> disturbances;
  const scenario::TrialStart start{sim, start_time, tasks.starts()};
  for (const auto& d : s.disturbances.all())
    if (auto active = d->start(start)) disturbances.push_back(std::move(active));
  Figures f;
  sim.run(
      s.termination.time_limit,
      [&](double time) {
        tasks.drive(time - start_time);
        for (const auto& d : disturbances) d->before_control(time - start_time, *sim.scene_data());
      },
      [&](const simulation::StepReport& r) {
        if (r.control) observe(controller.last_problem(), *r.control, f);
        return r.status == simulation::StepStatus::Ok;
      });
  summary = s.name + " (" + file + "): " + controller.formulation_summary();
  return f;
}

void print(const std::string& summary, const Figures& f) {
  std::cout << "== " << summary << "\n   " << f.steps << " steps, " << f.not_optimal << " not Optimal\n";
  for (const auto& [shape, steps] : f.shapes) std::cout << "   shape: " << shape << ": " << steps << " steps\n";
  std::cout << "   active sides (cold solve, nonzero multiplier): median " << quantile(f.active, 0.5) << ", 90% "
            << quantile(f.active, 0.9) << ", max " << quantile(f.active, 1.0) << " (rows median "
            << quantile(f.active_rows, 0.5) << ", bounds median " << quantile(f.active_bounds, 0.5) << ")\n";
  std::map<int, int> histogram;
  for (double a : f.active) ++histogram[static_cast<int>(a)];
  std::cout << "   active sides: steps";
  for (const auto& [count, steps] : histogram) std::cout << "  " << count << ": " << steps;
  std::cout << "\n   cold iterations median " << quantile(f.cold_iterations, 0.5) << ", 90% "
            << quantile(f.cold_iterations, 0.9) << "; the controller's (warm) median "
            << quantile(f.controller_iterations, 0.5) << ", 90% " << quantile(f.controller_iterations, 0.9)
            << ", direct warm start in " << 100.0 * mean(f.direct) << "% of steps\n";
  std::cout << "   condition of H median " << quantile(f.condition, 0.5) << ", max " << quantile(f.condition, 1.0)
            << "; on the null space of A_eq median " << quantile(f.reduced_condition, 0.5) << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  try {
    bool reduced = true;
    for (int a = 1; a < argc; ++a) {
      if (std::string(argv[a]) == "--explicit") {
        reduced = false;
        continue;
      }
      std::string summary;
      const Figures f = run_nominal_trial(argv[a], reduced, summary);
      print(summary, f);
    }
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 1;
  }
  return 0;
}
