// `wbtune bench model`: cost of one MuJoCo physics step of scenarios' scenes (--scenario,
// repeatable; default the paper's two; the robot held by a PD with gravity compensation at the
// initial state, so the state is realistic and a floating robot stands on its floor contacts)
// against the cost of the controller's model update plus the task quantities it reads every
// control step (the description's hands and soles, the CoM).
#include "wbtune/cli/bench_output.hpp"
#include "wbtune/cli/command_registry.hpp"
#include "wbtune/model/kinematics.hpp"
#include "wbtune/model/robot_model.hpp"
#include "wbtune/scenario/scenario_loader.hpp"
#include "wbtune/scenario/trial_runner.hpp"

#include <array>
#include <chrono>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;

double microseconds(Clock::duration d) { return std::chrono::duration<double, std::micro>(d).count(); }

struct MjModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct MjDataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

// The simulation's own copy of the model: contacts on, unlike the controller's RobotModel.
std::unique_ptr<mjModel, MjModelDeleter> load_simulation_model(const std::string& file) {
  if (!std::filesystem::is_regular_file(file)) throw wbtune::Error("bench model: model file '" + file + "' does not exist");
  std::array<char, 1024> message{};
  mjModel* m = mj_loadXML(file.c_str(), nullptr, message.data(), static_cast<int>(message.size()));
  if (!m) throw wbtune::Error("bench model: cannot load '" + file + "': " + std::string(message.data()));
  return std::unique_ptr<mjModel, MjModelDeleter>(m);
}

// Joint-space PD about the keyframe plus the bias forces: holds the robot near its pose. Gains
// scale with each joint's own inertia (diagonal of M) so every joint is critically damped at
// the same bandwidth, light wrists included.
void hold_pose(const mjModel* m, mjData* d, const std::vector<double>& reference) {
  // 20 Hz: stiff enough for the floating robot to stand on its soles; omega * timestep ~ 0.13.
  constexpr double omega = 2.0 * 3.14159265358979 * 20.0;
  for (int a = 0; a < m->nu; ++a) {
    if (m->actuator_trntype[a] != mjTRN_JOINT) continue;
    const int joint = m->actuator_trnid[2 * a];
    const int qadr = m->jnt_qposadr[joint], dof = m->jnt_dofadr[joint];
    const double inertia = d->qM[m->dof_Madr[dof]];
    const double torque = d->qfrc_bias[dof] +
                          omega * omega * inertia * (reference[static_cast<std::size_t>(qadr)] - d->qpos[qadr]) -
                          2.0 * omega * inertia * d->qvel[dof];
    d->ctrl[a] = torque / m->actuator_gear[6 * a];
  }
}

struct StepFigures {
  double median_us = 0.0;
  double mean_contacts = 0.0;
  double final_root_height = 0.0;
};

// Steps the simulation `steps` times from `keyframe`, calling `each_step(d)` after every step
// (untimed), and returns the median time of mj_step.
template <typename EachStep>
StepFigures time_steps(const std::string& file, const char* keyframe, int steps, EachStep&& each_step) {
  auto m = load_simulation_model(file);
  std::unique_ptr<mjData, MjDataDeleter> d(mj_makeData(m.get()));
  const int key = mj_name2id(m.get(), mjOBJ_KEY, keyframe);
  if (key >= 0) mj_resetDataKeyframe(m.get(), d.get(), key);
  mj_forward(m.get(), d.get());
  const std::vector<double> reference(d->qpos, d->qpos + m->nq);
  std::vector<double> samples;
  samples.reserve(static_cast<std::size_t>(steps));
  double contacts = 0.0;
  for (int s = 0; s < steps; ++s) {
    hold_pose(m.get(), d.get(), reference);  // qfrc_bias is from the previous step's forward pass
    const auto start = Clock::now();
    mj_step(m.get(), d.get());
    samples.push_back(microseconds(Clock::now() - start));
    contacts += d->ncon;
    each_step(m.get(), d.get());
  }
  const int root = m->nbody > 1 ? 1 : 0;
  return {wbtune::cli::quantile(samples, 0.5), contacts / steps, d->xpos[3 * root + 2]};
}

// The robot's coordinates must be the scene's first ones, at the same addresses (the models'
// convention, models/README.md), so a scene state is a controller state.
void check_robot_first(const wbtune::model::RobotModel& robot, const mjModel* scene, const std::string& file) {
  const mjModel* rm = robot.mj();
  for (int j = 0; j < rm->njnt; ++j) {
    const char* name = mj_id2name(rm, mjOBJ_JOINT, j);
    const int sj = name ? mj_name2id(scene, mjOBJ_JOINT, name) : j;
    if (sj < 0 || scene->jnt_qposadr[sj] != rm->jnt_qposadr[j])
      throw wbtune::Error("bench model: scene '" + file + "' does not start with the robot's coordinates (joint '" +
                          (name ? name : "#" + std::to_string(j)) + "'); the benchmark reads the robot state from them");
  }
}

struct ScenarioFigures {
  std::string name;
  bool floating = false;
  StepFigures physics;
  double update_us = 0.0, update_only_us = 0.0, checksum = 0.0;
};

// Physics steps of the scenario's scene, held at its initial state, and the controller's model
// update with the frames every control step reads (the description's hands and soles, the CoM).
ScenarioFigures run_scenario(const std::string& file, int steps) {
  namespace wm = wbtune::model;
  const wbtune::scenario::Scenario s = wbtune::scenario::load_scenario(file);
  const wbtune::scenario::TrialRunner runner(s);
  const wm::RobotModel& robot = runner.robot();
  const wm::RobotDescription& d = robot.description();
  std::vector<wm::Frame> frames;
  for (const std::string* name : {&d.right_hand_frame, &d.left_hand_frame, &d.left_sole_frame, &d.right_sole_frame})
    if (!name->empty()) frames.push_back(robot.frame(*name));
  ScenarioFigures f;
  f.name = s.name;
  f.floating = robot.floating_base();
  wm::RobotData data(robot);
  Eigen::VectorXd qpos(robot.nq()), qvel(robot.nv());
  wm::Matrix6X jacobian(6, robot.nv());
  wm::Matrix3X com_jacobian(3, robot.nv());
  std::vector<double> update_samples, update_only_samples;
  update_samples.reserve(static_cast<std::size_t>(steps));
  update_only_samples.reserve(static_cast<std::size_t>(steps));
  bool checked = false;
  const std::string keyframe = s.keyframe.empty() ? d.keyframe : s.keyframe;
  f.physics = time_steps(s.scene, keyframe.c_str(), steps, [&](const mjModel* m, mjData* md) {
    if (!checked) check_robot_first(robot, m, s.scene);
    checked = true;
    qpos = Eigen::Map<const Eigen::VectorXd>(md->qpos, robot.nq());
    qvel = Eigen::Map<const Eigen::VectorXd>(md->qvel, robot.nv());
    const auto start = Clock::now();
    wm::set_state(robot, data, qpos, qvel);
    wm::update(robot, data);
    const auto updated = Clock::now();
    for (const wm::Frame& frame : frames) {
      const wm::Pose pose = wm::frame_pose(robot, data, frame);
      wm::frame_jacobian(robot, data, frame, Eigen::Vector3d::Zero(), jacobian);
      const wm::Vector6 drift = wm::frame_drift(robot, data, frame);
      f.checksum += pose.position.sum() + jacobian(0, 0) + drift[0];
    }
    const Eigen::Vector3d com = wm::com_position(robot, data);
    wm::com_jacobian(robot, data, com_jacobian);
    const Eigen::Vector3d com_drift = wm::com_drift(robot, data);
    const auto end = Clock::now();
    update_samples.push_back(microseconds(end - start));
    update_only_samples.push_back(microseconds(updated - start));
    f.checksum += com.sum() + com_jacobian(0, 0) + com_drift.sum();
  });
  f.update_us = wbtune::cli::quantile(update_samples, 0.5);
  f.update_only_us = wbtune::cli::quantile(update_only_samples, 0.5);
  return f;
}

void run(int steps, const std::vector<std::string>& files, bool json) {
  if (steps < 1) throw wbtune::Error("bench model: --steps must be at least 1, got " + std::to_string(steps));
  std::vector<ScenarioFigures> runs;
  std::vector<std::string> names;
  std::vector<bool> floating;
  for (const std::string& file : files) {
    runs.push_back(run_scenario(file, steps));
    names.push_back(runs.back().name);
    floating.push_back(runs.back().floating);
  }
  const std::vector<std::string> suffixes = wbtune::cli::bench_suffixes(names, floating);
  wbtune::record::BenchFigures figures;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const ScenarioFigures& f = runs[i];
    const std::string& k = suffixes[i];
    if (!json)
      std::cout << "bench model: " << f.name << ": " << steps << " steps, mean contacts " << f.physics.mean_contacts
                << ", root height at the end " << f.physics.final_root_height << " m (checksum " << f.checksum << ")\n";
    figures.set("mj_step_us_" + k, f.physics.median_us);
    figures.set("model_update_us_" + k, f.update_us);
    figures.set("ratio_update_to_step_" + k, f.update_us / f.physics.median_us);
    figures.set("update_call_only_us_" + k, f.update_only_us);
    figures.set("mean_contacts_" + k, f.physics.mean_contacts);
    figures.set("final_root_height_" + k, f.physics.final_root_height);
    figures.set("scenario_" + k, f.name);
  }
  figures.set("steps", steps);
  wbtune::cli::print_bench_result(figures, json);
}

const wbtune::cli::RegisterCommand registration{
    {"bench", "model",
     "median time of a MuJoCo step of scenarios' scenes (held at their initial state) vs the controller's model update",
     [](CLI::App& app) {
       static bool json = false;
       static int steps = 2000;
       static std::vector<std::string> scenarios;
       app.add_flag("--json", json, "print the figures as one JSON object on the last line");
       app.add_option("--steps", steps, "physics steps per scenario (default 2000)");
       app.add_option("--scenario", scenarios,
                      "scenario file to run (repeatable; default: scenarios/obstacle_avoidance.yaml and heavy_weight.yaml)");
       app.callback([] { run(steps, scenarios.empty() ? wbtune::cli::shipped_bench_scenarios() : scenarios, json); });
     }}};

}  // namespace
