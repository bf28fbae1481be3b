// `wbtune bench model`: cost of one MuJoCo physics step on the iCub models (robot held by a PD
// with gravity compensation, so the state is realistic; the floating robot stands on its floor
// contacts) against the cost of the controller's model update plus the task quantities it reads
// every control step (right hand, both soles, CoM).
#include "wbtune/cli/bench_output.hpp"
#include "wbtune/cli/command_registry.hpp"
#include "wbtune/model/kinematics.hpp"
#include "wbtune/model/robot_model.hpp"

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

void run(int steps, const std::string& model_dir, bool json) {
  if (steps < 1) throw wbtune::Error("bench model: --steps must be at least 1, got " + std::to_string(steps));
  namespace wm = wbtune::model;
  const std::string fixed_file = model_dir + "/icub_fixed.xml", floating_file = model_dir + "/icub_floating.xml";

  const StepFigures fixed = time_steps(fixed_file, "home", steps, [](const mjModel*, mjData*) {});

  // The controller's model of the floating robot, fed every simulated state.
  const wm::RobotModel robot = wm::RobotModel::load(floating_file);
  wm::RobotData data(robot);
  const std::array<wm::Frame, 3> frames{robot.frame("r_hand"), robot.frame("l_sole"), robot.frame("r_sole")};
  const Eigen::Vector3d hand_offset(0.0, 0.0, 0.0);
  Eigen::VectorXd qpos(robot.nq()), qvel(robot.nv());
  wm::Matrix6X jacobian(6, robot.nv());
  wm::Matrix3X com_jacobian(3, robot.nv());
  std::vector<double> update_samples, update_only_samples;
  update_samples.reserve(static_cast<std::size_t>(steps));
  update_only_samples.reserve(static_cast<std::size_t>(steps));
  double checksum = 0.0;  // keeps the optimiser from dropping the measured work
  const StepFigures floating = time_steps(floating_file, "stand", steps, [&](const mjModel* m, mjData* d) {
    qpos = Eigen::Map<const Eigen::VectorXd>(d->qpos, m->nq);
    qvel = Eigen::Map<const Eigen::VectorXd>(d->qvel, m->nv);
    const auto start = Clock::now();
    wm::set_state(robot, data, qpos, qvel);
    wm::update(robot, data);
    const auto updated = Clock::now();
    for (const wm::Frame& frame : frames) {
      const wm::Pose pose = wm::frame_pose(robot, data, frame);
      wm::frame_jacobian(robot, data, frame, hand_offset, jacobian);
      const wm::Vector6 drift = wm::frame_drift(robot, data, frame);
      checksum += pose.position.sum() + jacobian(0, 0) + drift[0];
    }
    const Eigen::Vector3d com = wm::com_position(robot, data);
    wm::com_jacobian(robot, data, com_jacobian);
    const Eigen::Vector3d com_drift = wm::com_drift(robot, data);
    const auto end = Clock::now();
    update_samples.push_back(microseconds(end - start));
    update_only_samples.push_back(microseconds(updated - start));
    checksum += com.sum() + com_jacobian(0, 0) + com_drift.sum();
  });
  const double update_us = wbtune::cli::quantile(update_samples, 0.5);

  if (!json) {
    std::cout << "bench model: " << steps << " steps each, timestep " << robot.mj()->opt.timestep
              << " s; floating robot: mean contacts " << floating.mean_contacts << ", root height at the end "
              << floating.final_root_height << " m (checksum " << checksum << ")\n";
  }
  const nlohmann::json figures{{"mj_step_us_fixed", fixed.median_us},
                               {"mj_step_us_floating", floating.median_us},
                               {"model_update_us_floating", update_us},
                               {"ratio_update_to_step_floating", update_us / floating.median_us},
                               {"update_call_only_us_floating", wbtune::cli::quantile(update_only_samples, 0.5)},
                               {"mean_contacts_floating", floating.mean_contacts},
                               {"final_root_height_floating", floating.final_root_height},
                               {"steps", steps}};
  wbtune::cli::print_bench_result(figures, json);
}

const wbtune::cli::RegisterCommand registration{
    {"bench", "model",
     "median time of a MuJoCo step on iCub (fixed, floating with floor contacts) vs the controller's model update",
     [](CLI::App& app) {
       static bool json = false;
       static int steps = 2000;
       static std::string model_dir = std::string(WBTUNE_SOURCE_DIR) + "/models";
       app.add_flag("--json", json, "print the figures as one JSON object on the last line");
       app.add_option("--steps", steps, "physics steps per model (default 2000)");
       app.add_option("--models", model_dir, "directory holding icub_fixed.xml and icub_floating.xml");
       app.callback([] { run(steps, model_dir, json); });
     }}};

}  // namespace
