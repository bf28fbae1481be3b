#include "wbtune/simulation/simulator.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/common/text.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>
#include <span>

namespace wbtune::simulation {

namespace {
int joint_qpos_size(int type) { return type == mjJNT_FREE ? 7 : type == mjJNT_BALL ? 4 : 1; }
int joint_dof_size(int type) { return type == mjJNT_FREE ? 6 : type == mjJNT_BALL ? 3 : 1; }
}  // namespace

std::string to_string(StepStatus status) {
  static const EnumNames<StepStatus> names{{StepStatus::Ok, "ok"},
                                           {StepStatus::MujocoWarning, "mujoco_warning"},
                                           {StepStatus::NonFiniteState, "non_finite_state"},
                                           {StepStatus::Fallen, "fallen"},
                                           {StepStatus::ControllerFailure, "controller_failure"}};
  return names.name(status);
}

Simulator::Simulator(const std::string& scene_file, ControlLaw& controller, SimulatorSettings settings)
    : Simulator(load_scene(scene_file), controller, settings) {}

Simulator::Simulator(const Scene& scene, ControlLaw& controller, SimulatorSettings settings)
    : controller_(controller), settings_(settings) {
  const std::string& scene_file = scene.file;
  model_.reset(mj_copyModel(nullptr, scene.model.get()));
  if (!model_) throw Error("scene '" + scene_file + "': MuJoCo could not copy it (out of memory)");
  data_.reset(mj_makeData(model_.get()));

  const double dt = model_->opt.timestep;
  const double ratio = settings_.control_period / dt;
  if (!(settings_.control_period > 0.0) || std::abs(ratio - std::round(ratio)) > 1e-6 || std::round(ratio) < 1.0)
    throw Error("simulator: control_period " + number_text(settings_.control_period) +
                " s must be a positive multiple of the scene's timestep " + number_text(dt) + " s");
  steps_per_control_ = static_cast<int>(std::round(ratio));
  if (!(settings_.fall_height >= 0.0) || !(settings_.fall_tilt > 0.0))
    throw Error("simulator: fall_height must be >= 0 and fall_tilt > 0");

  const model::RobotModel& robot = controller.model();
  map_joints(robot.mj(), scene_file);
  if (!robot.floating_base()) root_body_ = -1;
  map_actuators(robot, scene_file);
  state_.qpos = Eigen::VectorXd::Zero(robot.nq());
  state_.qvel = Eigen::VectorXd::Zero(robot.nv());
  delivered_ = Eigen::VectorXd::Zero(robot.nu());
  reset();
}

// Joints by name, and the scene bodies that are the robot's.
void Simulator::map_joints(const mjModel* rm, const std::string& scene_file) {
  for (int j = 0; j < rm->njnt; ++j) {
    const int sj = scene_joint(rm, j, scene_file);
    const std::string name = joint_label(rm, j);
    if (model_->jnt_type[sj] != rm->jnt_type[j])
      throw Error("scene '" + scene_file + "': joint '" + name + "' has another type than in the robot model");
    qpos_map_.push_back({rm->jnt_qposadr[j], model_->jnt_qposadr[sj], joint_qpos_size(rm->jnt_type[j])});
    qvel_map_.push_back({rm->jnt_dofadr[j], model_->jnt_dofadr[sj], joint_dof_size(rm->jnt_type[j])});
    if (rm->jnt_type[j] == mjJNT_FREE) root_body_ = model_->jnt_bodyid[sj];
  }
  robot_body_.assign(static_cast<std::size_t>(model_->nbody), false);
  for (int b = 1; b < rm->nbody; ++b)
    if (const char* name = mj_id2name(rm, mjOBJ_BODY, b))
      if (const int sb = mj_name2id(model_.get(), mjOBJ_BODY, name); sb > 0) robot_body_[static_cast<std::size_t>(sb)] = true;
}

// Actuators: robot actuator column j drives robot dof d with gear S(d, j); the scene motor on
// the same joint gets the ctrl that produces the same generalised force.
void Simulator::map_actuators(const model::RobotModel& robot, const std::string& scene_file) {
  const mjModel* rm = robot.mj();
  const Eigen::MatrixXd& S = robot.actuation_selection();
  for (int j = 0; j < robot.nu(); ++j) {
    int robot_dof = -1;
    for (int i = 0; i < robot.nv(); ++i)
      if (S(i, j) != 0.0) robot_dof = i;
    const int robot_joint = rm->dof_jntid[robot_dof];
    const char* joint_name = mj_id2name(rm, mjOBJ_JOINT, robot_joint);
    const int scene_joint = mj_name2id(model_.get(), mjOBJ_JOINT, joint_name);
    int found = -1;
    for (int a = 0; a < model_->nu; ++a)
      if (model_->actuator_trntype[a] == mjTRN_JOINT && model_->actuator_trnid[2 * a] == scene_joint) found = a;
    if (found < 0) throw Error("scene '" + scene_file + "' has no actuator on joint '" + joint_name + "'");
    if (model_->actuator_gaintype[found] != mjGAIN_FIXED || model_->actuator_biastype[found] != mjBIAS_NONE ||
        model_->actuator_dyntype[found] != mjDYN_NONE)
      throw Error("scene '" + scene_file + "': actuator on joint '" + joint_name +
                  "' is not a plain torque motor (fixed gain, no bias, no dynamics)");
    const double force_per_ctrl = model_->actuator_gainprm[found * mjNGAIN] * model_->actuator_gear[6 * found];
    if (force_per_ctrl == 0.0) throw Error("scene '" + scene_file + "': actuator on '" + joint_name + "' has zero gain");
    actuator_map_.push_back({found, S(robot_dof, j) / force_per_ctrl});
  }
}

// The scene's joint that is robot joint `j`: by name, or for an unnamed free joint (the norm in
// published MJCF) the free joint of the scene body named like the robot's root body.
int Simulator::scene_joint(const mjModel* robot, int j, const std::string& scene_file) const {
  if (const char* name = mj_id2name(robot, mjOBJ_JOINT, j)) {
    const int sj = mj_name2id(model_.get(), mjOBJ_JOINT, name);
    if (sj < 0) throw Error("scene '" + scene_file + "' has no joint '" + name + "' of the robot model");
    return sj;
  }
  const char* body = mj_id2name(robot, mjOBJ_BODY, robot->jnt_bodyid[j]);
  if (robot->jnt_type[j] != mjJNT_FREE || body == nullptr)
    throw Error("robot model: joint " + std::to_string(j) + " (on body " +
                (body ? "'" + std::string(body) + "'" : "#" + std::to_string(robot->jnt_bodyid[j])) +
                ") has no name: the simulation maps the robot into its scene by joint names; name it "
                "(<joint name=\"...\">) — only the root's free joint may stay unnamed");
  const int scene_body_id = mj_name2id(model_.get(), mjOBJ_BODY, body);
  if (scene_body_id < 0) throw Error("scene '" + scene_file + "' has no body '" + body + "', the robot's root");
  for (int sj = 0; sj < model_->njnt; ++sj)
    if (model_->jnt_bodyid[sj] == scene_body_id && model_->jnt_type[sj] == mjJNT_FREE) return sj;
  throw Error("scene '" + scene_file + "': body '" + body + "', the robot's root, has no free joint as in the robot model");
}

std::string Simulator::joint_label(const mjModel* robot, int j) {
  if (const char* name = mj_id2name(robot, mjOBJ_JOINT, j)) return name;
  const char* body = mj_id2name(robot, mjOBJ_BODY, robot->jnt_bodyid[j]);
  return std::string("free joint of '") + (body ? body : "?") + "'";
}

std::vector<std::string> Simulator::robot_self_contacts() const {
  const mjModel* m = model_.get();
  auto label = [&](int geom) {
    const char* g = mj_id2name(m, mjOBJ_GEOM, geom);
    const char* b = mj_id2name(m, mjOBJ_BODY, m->geom_bodyid[geom]);
    return (g ? std::string(g) : "geom #" + std::to_string(geom)) + " (" + (b ? b : "?") + ")";
  };
  std::vector<std::string> pairs;
  std::set<std::pair<int, int>> seen;  // MuJoCo reports up to 4 contacts per geom pair
  for (int c = 0; c < data_->ncon; ++c) {
    const mjContact& contact = data_->contact[c];
    const int b1 = m->geom_bodyid[contact.geom1], b2 = m->geom_bodyid[contact.geom2];
    if (!robot_body_[static_cast<std::size_t>(b1)] || !robot_body_[static_cast<std::size_t>(b2)]) continue;
    if (seen.emplace(std::min(contact.geom1, contact.geom2), std::max(contact.geom1, contact.geom2)).second)
      pairs.push_back(label(contact.geom1) + " / " + label(contact.geom2));
  }
  return pairs;
}

void Simulator::restrict_robot_collisions_to_environment() {
  mjModel* m = model_.get();
  for (int g = 0; g < m->ngeom; ++g) {
    if (!robot_body_[static_cast<std::size_t>(m->geom_bodyid[g])]) continue;
    if (m->geom_contype[g] == 0 && m->geom_conaffinity[g] == 0) continue;  // never collides anyway
    // (2 & 1) || (2 & 1) = 0 between two robot geoms; (2 & a) || (t & 1) with an environment
    // geom of MuJoCo's default t = a = 1 is 1.
    m->geom_contype[g] = 2;
    m->geom_conaffinity[g] = 1;
  }
}

int Simulator::scene_body(const std::string& name) const {
  const int id = mj_name2id(model_.get(), mjOBJ_BODY, name.c_str());
  if (id < 0) throw Error("simulator: the scene has no body '" + name + "'");
  return id;
}

void Simulator::reset(const std::string& scene_keyframe) {
  if (scene_keyframe.empty()) {
    mj_resetData(model_.get(), data_.get());
  } else {
    const int key = mj_name2id(model_.get(), mjOBJ_KEY, scene_keyframe.c_str());
    if (key < 0) throw Error("simulator: the scene has no keyframe '" + scene_keyframe + "'");
    mj_resetDataKeyframe(model_.get(), data_.get(), key);
  }
  mj_forward(model_.get(), data_.get());
  for (int i = 0; i < mjNWARNING; ++i) warning_counts_[i] = data_->warning[i].number;
  finished_ = false;
  for (const auto& p : perturbations_) p->reset();
  report_ = StepReport{};
  report_.time = data_->time;
}

void Simulator::set_robot_state(const control::RobotState& state) {
  const model::RobotModel& robot = controller_.model();
  if (state.qpos.size() != robot.nq() || state.qvel.size() != robot.nv())
    throw Error("simulator: robot state has " + std::to_string(state.qpos.size()) + "/" +
                std::to_string(state.qvel.size()) + " coordinates, expected nq/nv = " + std::to_string(robot.nq()) +
                "/" + std::to_string(robot.nv()));
  if (!state.qpos.allFinite() || !state.qvel.allFinite()) throw Error("simulator: robot state is not finite");
  for (const Range& r : qpos_map_)
    for (int k = 0; k < r.size; ++k) data_->qpos[r.scene + k] = state.qpos[r.robot + k];
  for (const Range& r : qvel_map_)
    for (int k = 0; k < r.size; ++k) data_->qvel[r.scene + k] = state.qvel[r.robot + k];
  mj_forward(model_.get(), data_.get());
}

const control::RobotState& Simulator::robot_state() {
  for (const Range& r : qpos_map_)
    for (int k = 0; k < r.size; ++k) state_.qpos[r.robot + k] = data_->qpos[r.scene + k];
  for (const Range& r : qvel_map_)
    for (int k = 0; k < r.size; ++k) state_.qvel[r.robot + k] = data_->qvel[r.scene + k];
  return state_;
}

Perturbation& Simulator::add_perturbation(std::unique_ptr<Perturbation> perturbation) {
  if (!perturbation) throw Error("simulator: add_perturbation needs a perturbation, not null");
  perturbations_.push_back(std::move(perturbation));
  return *perturbations_.back();
}

void Simulator::fail(StepStatus status, std::string message) {
  report_.status = status;
  report_.message = std::move(message);
  finished_ = true;
}

void Simulator::check_fall() {
  if (root_body_ < 0) return;
  const double height = data_->xpos[3 * root_body_ + 2];
  const double cos_tilt = std::clamp(data_->xmat[9 * root_body_ + 8], -1.0, 1.0);
  if (height < settings_.fall_height)
    fail(StepStatus::Fallen, "root height " + number_text(height) + " m below " + number_text(settings_.fall_height));
  else if (std::acos(cos_tilt) > settings_.fall_tilt)
    fail(StepStatus::Fallen, "root tilted " + number_text(std::acos(cos_tilt)) + " rad past " +
                                 number_text(settings_.fall_tilt));
}

const StepReport& Simulator::step() {
  if (finished_) throw Error("simulator: the trial has ended (" + to_string(report_.status) + ": " + report_.message + ")");
  report_.status = StepStatus::Ok;
  report_.message.clear();
  report_.physics_steps = 0;
  report_.physics_us = 0.0;

  const control::RobotState& state = robot_state();
  if (!state.qpos.allFinite() || !state.qvel.allFinite()) {
    fail(StepStatus::NonFiniteState, "robot state is not finite at t = " + number_text(data_->time));
    return report_;
  }
  if (!command_motors(state)) return report_;

  const auto start = std::chrono::steady_clock::now();
  step_physics();
  report_.physics_us =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
  report_.time = data_->time;
  if (!finished_) check_fall();
  return report_;
}

bool Simulator::command_motors(const control::RobotState& state) {
  try {
    const Eigen::VectorXd& command = controller_.command(state, data_->time);
    if (command.size() != delivered_.size())
      throw Error("it returned " + std::to_string(command.size()) + " torques for " + std::to_string(delivered_.size()) +
                  " actuators");
    report_.command = &command;
    delivered_ = command;
  } catch (const std::exception& e) {
    fail(StepStatus::ControllerFailure, std::string("controller: ") + e.what());
    return false;
  }
  const std::span<double> torques(delivered_.data(), static_cast<std::size_t>(delivered_.size()));
  for (const auto& p : perturbations_) p->on_torques(data_->time, torques);
  for (std::size_t j = 0; j < actuator_map_.size(); ++j)
    data_->ctrl[actuator_map_[j].scene_actuator] = delivered_[static_cast<Eigen::Index>(j)] * actuator_map_[j].ctrl_per_torque;
  return true;
}

void Simulator::step_physics() {
  for (int s = 0; s < steps_per_control_; ++s) {
    const double before = data_->time;
    for (const auto& p : perturbations_) p->before_physics(before, *data_);
    mj_step(model_.get(), data_.get());
    ++report_.physics_steps;
    for (int i = 0; i < mjNWARNING; ++i) {
      if (data_->warning[i].number == warning_counts_[i]) continue;
      warning_counts_[i] = data_->warning[i].number;
      fail(StepStatus::MujocoWarning, "MuJoCo warning " + std::to_string(i) + " (info " +
                                          std::to_string(data_->warning[i].lastinfo) + ") at t = " + number_text(before));
    }
    // MuJoCo resets the state (time back to 0) after a bad acceleration.
    if (!finished_ && data_->time <= before) fail(StepStatus::MujocoWarning, "MuJoCo reset the simulation state");
    if (finished_) return;
    bool finite = true;
    for (int i = 0; i < model_->nq && finite; ++i) finite = std::isfinite(data_->qpos[i]);
    for (int i = 0; i < model_->nv && finite; ++i) finite = std::isfinite(data_->qvel[i]);
    if (!finite) {
      fail(StepStatus::NonFiniteState, "scene state is not finite at t = " + number_text(data_->time));
      return;
    }
  }
}

const StepReport& Simulator::run(double duration, const std::function<void(double)>& before_control,
                                 const std::function<bool(const StepReport&)>& after_step) {
  if (!(duration >= 0.0)) throw Error("simulator: run duration must be >= 0");
  const double end = data_->time + duration - 0.5 * model_->opt.timestep;
  while (data_->time < end && !finished_) {
    if (before_control) before_control(data_->time);
    const StepReport& r = step();
    if (after_step && !after_step(r)) break;
  }
  return report_;
}

}  // namespace wbtune::simulation
