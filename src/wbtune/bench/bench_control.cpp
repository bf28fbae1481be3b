// `wbtune bench control`: cost of one whole-body control step (model update + QP assembly +
// solve + torques) and of one MuJoCo physics step, measured over realistic closed-loop runs:
// the fixed-base hand rise of the obstacle scenario (3 s) and the floating robot standing
// and reaching 10 cm forward (4 s). Also prints the tracking errors, so that control periods
// can be compared (--period), and can record real controller QPs as JSON (--record-qp DIR).
#include "wbtune/cli/bench_output.hpp"
#include "wbtune/cli/command_registry.hpp"
#include "wbtune/control/icub_setups.hpp"
#include "wbtune/qp/qp_io.hpp"
#include "wbtune/simulation/simulator.hpp"

#include <cmath>
#include <string>
#include <vector>

namespace {

using namespace wbtune;

struct RunFigures {
  std::vector<double> control_us, cpu_us, model_us, build_us, qp_us, iterations, physics_us;
  int direct_warm_starts = 0;  // steps whose QP reused the previous active set directly
  double hand_rms = 0.0, max_com_error = 0.0;
  int fallbacks = 0;
  std::string status;
};

std::string model_file(const std::string& name) { return std::string(WBTUNE_SOURCE_DIR) + "/models/" + name; }

void record(const std::string& dir, const std::string& name, const control::WholeBodyController& controller,
            const std::string& note) {
  if (dir.empty()) return;
  qp::save_qp(dir + "/" + name, controller.last_problem(), note, qp::QpStatus::Optimal);
}

void collect(RunFigures& f, const simulation::StepReport& r) {
  f.control_us.push_back(r.control->timings.total);
  f.cpu_us.push_back(r.control->timings.cpu_total);
  f.qp_us.push_back(r.control->timings.qp);
  f.model_us.push_back(r.control->timings.model);
  f.build_us.push_back(r.control->timings.build);
  f.iterations.push_back(r.control->qp_iterations);
  if (r.control->qp_direct_warm_start) ++f.direct_warm_starts;
  if (r.physics_steps > 0) f.physics_us.push_back(r.physics_us / r.physics_steps);
  if (r.control->mode != control::ControlMode::Optimal) ++f.fallbacks;
}

RunFigures run_fixed(double period, const std::string& record_dir) {
  const model::RobotModel robot = model::RobotModel::load(model_file("icub_fixed.xml"));
  control::WholeBodyController controller(robot);
  const auto tasks = control::add_fixed_base_reaching_tasks(robot, controller, robot.keyframe_qpos("home"));
  simulation::SimulatorSettings settings;
  settings.control_period = period;
  simulation::Simulator sim(model_file("scene_obstacle.xml"), controller, settings);
  sim.reset("home");
  const Eigen::Vector3d start = tasks.hand->reference_position(), rise(0, 0, 0.25);
  RunFigures f;
  double squared = 0.0;
  const auto& last = sim.run(
      3.0,
      [&](double t) {
        const auto b = control::minimum_jerk(t, 2.5);
        tasks.hand->set_reference(start + b.s * rise, b.ds * rise, b.dds * rise);
      },
      [&](const simulation::StepReport& r) {
        collect(f, r);
        squared += r.control->tasks[2].error.squaredNorm();
        if (std::abs(r.time - 1.25) < 0.5 * period) record(record_dir, "controller_fixed_reach.json", controller,
                                                           "wbtune bench control: fixed-base iCub, hand rising, t = 1.25 s");
        return true;
      });
  f.hand_rms = std::sqrt(squared / static_cast<double>(f.control_us.size()));
  f.status = simulation::to_string(last.status);
  return f;
}

RunFigures run_floating(double period, const std::string& record_dir) {
  const model::RobotModel robot = model::RobotModel::load(model_file("icub_floating.xml"));
  control::WholeBodyController controller(robot);
  const auto tasks = control::add_balancing_tasks(robot, controller, robot.keyframe_qpos("stand"), true);
  simulation::SimulatorSettings settings;
  settings.control_period = period;
  simulation::Simulator sim(model_file("icub_floating.xml"), controller, settings);
  sim.reset("stand");
  const Eigen::Vector3d start = tasks.hand->reference_position(), reach(0.10, 0, 0);
  RunFigures f;
  double squared = 0.0;
  const auto& last = sim.run(
      4.0,
      [&](double t) {
        const auto b = control::minimum_jerk(t - 0.5, 2.0);
        tasks.hand->set_reference(start + b.s * reach, b.ds * reach, b.dds * reach);
      },
      [&](const simulation::StepReport& r) {
        collect(f, r);
        for (const auto& task : r.control->tasks)
          if (task.name == "right_hand") squared += task.error.squaredNorm();
        f.max_com_error = std::max(f.max_com_error, r.control->tasks[0].error.cwiseAbs().maxCoeff());
        if (std::abs(r.time - 1.5) < 0.5 * period)
          record(record_dir, "controller_floating_reach.json", controller,
                 "wbtune bench control: floating iCub on both feet, hand reaching forward, t = 1.5 s");
        if (std::abs(r.time - 0.1) < 0.5 * period)
          record(record_dir, "controller_floating_stand.json", controller,
                 "wbtune bench control: floating iCub standing on both feet, t = 0.1 s");
        return true;
      });
  f.hand_rms = std::sqrt(squared / static_cast<double>(f.control_us.size()));
  f.status = simulation::to_string(last.status);
  return f;
}

// Two QPs not met in the runs above: the explicit (unreduced) floating QP, and an infeasible
// one (shoulder rushing into its limit with 0.2 N m motors; the controller then falls back).
void record_special(const std::string& dir) {
  if (dir.empty()) return;
  {
    const model::RobotModel robot = model::RobotModel::load(model_file("icub_floating.xml"));
    control::ControllerSettings settings;
    settings.reduce_contact_chains = false;
    control::WholeBodyController controller(robot, settings);
    const Eigen::VectorXd stand = robot.keyframe_qpos("stand");
    control::add_balancing_tasks(robot, controller, stand, true);
    Eigen::VectorXd qvel = Eigen::VectorXd::Zero(robot.nv());
    qvel[robot.joint_dof("r_elbow")] = 0.5;
    controller.compute({stand, qvel}, 0.0);
    record(dir, "controller_floating_explicit.json", controller,
           "wbtune bench control: floating iCub standing, explicit variant (qdd and f, sole rows as equalities)");
  }
  {
    const model::RobotModel robot = model::RobotModel::load(model_file("icub_fixed.xml"));
    control::WholeBodyController controller(robot);
    control::add_fixed_base_reaching_tasks(robot, controller, robot.keyframe_qpos("home"));
    controller.set_torque_limits(Eigen::VectorXd::Constant(robot.nu(), -0.2), Eigen::VectorXd::Constant(robot.nu(), 0.2));
    control::RobotState state{robot.keyframe_qpos("home"), Eigen::VectorXd::Zero(robot.nv())};
    const int dof = robot.joint_dof("r_shoulder_pitch");
    state.qpos[robot.joint_qpos("r_shoulder_pitch")] = robot.position_upper()[dof] - 0.01;
    state.qvel[dof] = 10.0;
    const control::ControlOutput& out = controller.compute(state, 0.0);
    if (out.qp_status == qp::QpStatus::Infeasible)
      qp::save_qp(dir + "/controller_fixed_infeasible.json", controller.last_problem(),
                  "wbtune bench control: fixed iCub, shoulder pitch 10 rad/s into its limit with 0.2 N m torque limits",
                  qp::QpStatus::Infeasible);
  }
}

const wbtune::cli::RegisterCommand reg{
    {"bench", "control", "whole-body control step and physics step times in closed-loop iCub runs",
     [](CLI::App& app) {
       static bool json = false;
       static double period = simulation::SimulatorSettings{}.control_period;
       static std::string record_dir;
       app.add_flag("--json", json, "print one JSON object as the last line");
       app.add_option("--period", period, "control period in s (multiple of the 1 ms physics step)");
       app.add_option("--record-qp", record_dir, "directory to save three real controller QPs into (JSON)");
       app.callback([] {
         const RunFigures fixed = run_fixed(period, record_dir);
         const RunFigures floating = run_floating(period, record_dir);
         record_special(record_dir);
         using wbtune::cli::quantile;
         const nlohmann::json figures = {
             {"control_period_s", period},
             {"control_step_us_median_fixed", quantile(fixed.control_us, 0.5)},
             {"control_step_us_median_floating", quantile(floating.control_us, 0.5)},
             {"control_step_us_p99_floating", quantile(floating.control_us, 0.99)},
             {"control_step_cpu_us_median_fixed", quantile(fixed.cpu_us, 0.5)},
             {"control_step_cpu_us_median_floating", quantile(floating.cpu_us, 0.5)},
             {"control_step_cpu_us_p99_floating", quantile(floating.cpu_us, 0.99)},
             {"qp_us_median_fixed", quantile(fixed.qp_us, 0.5)},
             {"qp_us_median_floating", quantile(floating.qp_us, 0.5)},
             {"model_us_median_floating", quantile(floating.model_us, 0.5)},
             {"build_us_median_floating", quantile(floating.build_us, 0.5)},
             {"qp_iterations_p99_floating", quantile(floating.iterations, 0.99)},
             {"qp_iterations_median_floating", quantile(floating.iterations, 0.5)},
             {"qp_direct_warm_start_fraction_floating",
              static_cast<double>(floating.direct_warm_starts) / static_cast<double>(floating.control_us.size())},
             {"mj_step_us_fixed", quantile(fixed.physics_us, 0.5)},
             {"mj_step_us_floating", quantile(floating.physics_us, 0.5)},
             {"hand_rms_error_mm_fixed", 1e3 * fixed.hand_rms},
             {"hand_rms_error_mm_floating", 1e3 * floating.hand_rms},
             {"com_max_error_mm_floating", 1e3 * floating.max_com_error},
             {"fallback_steps", fixed.fallbacks + floating.fallbacks},
             {"status_fixed", fixed.status},
             {"status_floating", floating.status}};
         wbtune::cli::print_bench_result(figures, json);
       });
     }}};

}  // namespace
