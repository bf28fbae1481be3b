#include "wbtune/control/whole_body_controller.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/common/text.hpp"
#include "wbtune/model/kinematics.hpp"

#include <chrono>
#include <cmath>
#include <ctime>

namespace wbtune::control {

namespace {
using Clock = std::chrono::steady_clock;
double micros(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::micro>(b - a).count();
}
double thread_cpu_micros() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e6 * static_cast<double>(ts.tv_sec) + 1e-3 * static_cast<double>(ts.tv_nsec);
}
}  // namespace

std::string to_string(ControlMode mode) {
  switch (mode) {
    case ControlMode::Optimal: return "optimal";
    case ControlMode::Softened: return "softened";
    case ControlMode::SafeFallback: return "safe_fallback";
  }
  return "unknown";
}

namespace {
// A torque controller needs motors; say where they come from for the kind of model at hand.
const model::RobotModel& with_actuators(const model::RobotModel& model) {
  if (model.nu() > 0) return model;
  const std::string& file = model.description().model_file;
  const bool urdf = model::is_urdf_file(file);
  throw Error("whole-body controller: robot model '" + file + "' has no actuators" +
              (urdf ? std::string(": a URDF carries none; name it in a robot description, whose torque_limits "
                                  "(joint -> N m) or the URDF's own efforts generate one motor per joint")
                    : std::string(": add an <actuator> section with one <motor> per driven joint")));
}
}  // namespace

WholeBodyController::WholeBodyController(const model::RobotModel& model, ControllerSettings settings)
    : model_(with_actuators(model)),
      data_(model),
      settings_(settings),
      torque_lower_(model.torque_lower()),
      torque_upper_(model.torque_upper()),
      reduced_{WholeBodyFormulation(model, Variant::Reduced), {}, qp::ActiveSetSolver(settings.qp)},
      explicit_{WholeBodyFormulation(model, Variant::Explicit), {}, qp::ActiveSetSolver(settings.qp)},
      softened_{WholeBodyFormulation(model, Variant::Softened), {}, qp::ActiveSetSolver(settings.qp)} {
  if (!(settings_.limit_horizon > 0.0) || !std::isfinite(settings_.limit_horizon))
    throw Error("controller settings: limit_horizon " + number_text(settings_.limit_horizon) + " must be > 0");
  for (double reg : {settings_.acceleration_regularisation, settings_.force_regularisation})
    if (!(reg > 0.0) || !std::isfinite(reg))
      throw Error("controller settings: acceleration/force regularisation must be finite and > 0 (H must be positive definite)");
  if (!(settings_.torque_regularisation >= 0.0) || !(settings_.softened_contact_weight > 0.0) ||
      !(settings_.fallback_damping >= 0.0) || !(settings_.contact_velocity_gain >= 0.0))
    throw Error("controller settings: torque regularisation, softened contact weight, fallback damping and contact "
                "velocity gain must be >= 0 (softened weight > 0)");
  set_torque_limits(torque_lower_, torque_upper_);
  known_generalised_force_ = Eigen::VectorXd::Zero(model.nv());
  known_force_jacobian_.resize(6, model.nv());
  output_.tau = Eigen::VectorXd::Zero(model.nu());
  output_.qdd = Eigen::VectorXd::Zero(model.nv());
}

void WholeBodyController::add_task_impl(std::unique_ptr<Task> task) {
  if (!task) throw Error("whole-body controller: null task");
  for (const auto& t : tasks_)
    if (t->name() == task->name()) throw Error("whole-body controller: a task named '" + task->name() + "' exists already");
  if (task->matrix().cols() != model_.nv())
    throw Error("whole-body controller: task '" + task->name() + "' was made for another model");
  output_.tasks.push_back({task->name(), Eigen::VectorXd::Zero(task->dimension()), Eigen::VectorXd::Zero(task->dimension())});
  tasks_.push_back(std::move(task));
}

Task& WholeBodyController::task(const std::string& name) {
  for (const auto& t : tasks_)
    if (t->name() == name) return *t;
  const std::string known = joined(tasks_, [](const auto& t) { return t->name(); });
  throw Error("whole-body controller: no task named '" + name + "' (tasks: " + known + ")");
}

SoleContact& WholeBodyController::add_contact(std::string name, const std::string& frame,
                                              std::vector<Eigen::Vector3d> points, ContactParameters parameters) {
  for (const auto& c : contacts_)
    if (c->name() == name) throw Error("whole-body controller: a contact named '" + name + "' exists already");
  contacts_.push_back(std::make_unique<SoleContact>(model_, std::move(name), frame, std::move(points), parameters));
  contact_set_dirty_ = true;
  return *contacts_.back();
}

void WholeBodyController::add_sole_contacts(ContactParameters parameters) {
  const model::RobotDescription& description = model_.description();
  if (description.left_sole_frame.empty() || description.right_sole_frame.empty())
    throw Error("whole-body controller: contacts on both soles need the robot description to name them "
                "(frames.left_sole and frames.right_sole" +
                (description.file.empty() ? std::string("; the robot was loaded from its model file alone, '") +
                                                description.model_file + "': name a robot description instead"
                                          : std::string(" in '") + description.file + "'") +
                ")");
  // The description's polygons when it has them (validated by SoleContact), else the defaults.
  auto polygon = [](const std::vector<Eigen::Vector3d>& points) { return points.empty() ? default_sole_points() : points; };
  add_contact("left_sole", description.left_sole_frame, polygon(description.left_sole_points), parameters);
  add_contact("right_sole", description.right_sole_frame, polygon(description.right_sole_points), parameters);
}

void WholeBodyController::set_contact_active(const std::string& name, bool active) {
  for (const auto& c : contacts_) {
    if (c->name() != name) continue;
    if (c->active() != active) contact_set_dirty_ = true;
    c->set_active(active);
    return;
  }
  throw Error("whole-body controller: no contact named '" + name + "'");
}

void WholeBodyController::set_known_force(const std::string& name, const std::string& frame,
                                          const Eigen::Vector3d& offset, const Eigen::Vector3d& force) {
  if (!offset.allFinite() || !force.allFinite())
    throw Error("whole-body controller: known force '" + name + "' needs a finite offset and force");
  KnownForce known{name, model_.frame(frame), offset, force};
  for (KnownForce& k : known_forces_)
    if (k.name == name) {
      k = known;
      return;
    }
  known_forces_.push_back(known);
}

void WholeBodyController::set_payload(const std::string& frame, const Eigen::Vector3d& offset, double mass) {
  if (!std::isfinite(mass) || mass < 0.0)
    throw Error("whole-body controller: payload mass " + number_text(mass) + " must be finite and >= 0");
  const mjtNum* g = model_.mj()->opt.gravity;
  set_known_force("payload", frame, offset, mass * Eigen::Vector3d(g[0], g[1], g[2]));
}

void WholeBodyController::set_torque_limits(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper) {
  if (lower.size() != model_.nu() || upper.size() != model_.nu())
    throw Error("whole-body controller: torque limits have " + std::to_string(lower.size()) + "/" +
                std::to_string(upper.size()) + " entries, expected nu = " + std::to_string(model_.nu()));
  for (int j = 0; j < model_.nu(); ++j)
    if (std::isnan(lower[j]) || std::isnan(upper[j]) || lower[j] > 0.0 || upper[j] < 0.0)
      throw Error("whole-body controller: torque limits of actuator " + std::to_string(j) + " are [" +
                  number_text(lower[j]) + ", " + number_text(upper[j]) + "], expected lower <= 0 <= upper");
  torque_lower_ = lower;
  torque_upper_ = upper;
}

void WholeBodyController::refresh_contact_set() {
  active_contacts_.clear();
  for (const auto& c : contacts_)
    if (c->active()) active_contacts_.push_back(c.get());
  for (Stage* stage : {&reduced_, &explicit_, &softened_}) {
    stage->formulation.resize(model_, active_contacts_, settings_, stage->problem);
    stage->solver.clear_warm_start();
  }
  int points = 0;
  for (const SoleContact* c : active_contacts_) points += c->point_count();
  output_.contact_forces = Eigen::VectorXd::Zero(3 * points);
  contact_set_dirty_ = false;
}

std::vector<ContactChain> WholeBodyController::contact_chains() {
  if (contact_set_dirty_) refresh_contact_set();
  return (settings_.reduce_contact_chains ? reduced_ : explicit_).formulation.contact_chains();
}

std::string WholeBodyController::formulation_summary() {
  const std::vector<ContactChain> chains = contact_chains();
  std::string text = settings_.reduce_contact_chains
                         ? "reduced QP (contact chains eliminated where possible)"
                         : "explicit QP (settings.reduce_contact_chains is off: every sole row is an equality)";
  if (chains.empty()) text += "; no active contacts";
  for (const ContactChain& c : chains) {
    text += "\n  " + c.contact + ": ";
    if (!c.eliminated) {
      text += "general path: " + c.reason;
      continue;
    }
    text += "eliminated, 6 of its " + std::to_string(c.chain.size()) + " chain joints substituted (";
    text += c.eliminated_joints.empty() ? std::string("chosen at the first control step")
                                        : joined(c.eliminated_joints);
    text += ")";
  }
  return text;
}

bool WholeBodyController::solution_usable(const qp::QpResult& result, const qp::QpProblem& problem) {
  return result.status == qp::QpStatus::Optimal && result.x.size() == problem.variables() && result.x.allFinite();
}

void WholeBodyController::safe_fallback(const RobotState& state) {
  const std::vector<int>& dofs = explicit_.formulation.actuated_dofs();
  const Eigen::VectorXd& gears = explicit_.formulation.actuator_gears();
  for (int j = 0; j < model_.nu(); ++j) {
    const int dof = dofs[static_cast<std::size_t>(j)];
    // Bias forces only (not the passive ones: compensating the joint damping would remove it).
    double tau = (data_.bias_forces[dof] - known_generalised_force_[dof] - settings_.fallback_damping * state.qvel[dof]) /
                 gears[j];
    if (!std::isfinite(tau)) tau = 0.0;
    output_.tau[j] = tau;
  }
  output_.qdd.setZero();
  output_.contact_forces.setZero();
  output_.qp_iterations = 0;
  output_.qp_direct_warm_start = false;
  output_.mode = ControlMode::SafeFallback;
}

const ControlOutput& WholeBodyController::compute(const RobotState& state, double time) {
  const double cpu0 = thread_cpu_micros();
  const auto t0 = Clock::now();
  evaluate_at(state);
  const auto t1 = Clock::now();
  output_.time = time;
  solve_with_fallbacks(state, t1);
  send_admissible_torques();
  for (std::size_t i = 0; i < tasks_.size(); ++i) {
    output_.tasks[i].error = tasks_[i]->error();
    output_.tasks[i].error_rate = tasks_[i]->error_rate();
  }
  const auto t4 = Clock::now();
  output_.timings.model = micros(t0, t1);
  output_.timings.total = micros(t0, t4);
  output_.timings.cpu_total = thread_cpu_micros() - cpu0;
  return output_;
}

void WholeBodyController::evaluate_at(const RobotState& state) {
  if (contact_set_dirty_) refresh_contact_set();
  model::set_state(model_, data_, state.qpos, state.qvel);
  model::update(model_, data_);
  for (const auto& t : tasks_) t->update(model_, data_);
  for (const auto& c : contacts_)
    if (c->active()) c->update(model_, data_);
  known_generalised_force_.setZero();
  for (const KnownForce& k : known_forces_) {
    model::frame_jacobian(model_, data_, k.frame, k.offset, known_force_jacobian_);
    known_generalised_force_.noalias() += known_force_jacobian_.topRows(3).transpose() * k.force;
  }
}

void WholeBodyController::build_stage(Stage& stage) {
  stage.formulation.build(data_, tasks_, active_contacts_, settings_, torque_lower_, torque_upper_,
                          known_generalised_force_, stage.problem);
}

void WholeBodyController::solve_with_fallbacks(const RobotState& state, std::chrono::steady_clock::time_point evaluated) {
  // Reduced QP unless disabled or a leg is singular this step; the explicit QP otherwise.
  Stage* stage = settings_.reduce_contact_chains ? &reduced_ : &explicit_;
  if (!stage->formulation.build(data_, tasks_, active_contacts_, settings_, torque_lower_, torque_upper_,
                                known_generalised_force_, stage->problem)) {
    stage = &explicit_;
    build_stage(*stage);
  }
  if (stage->layout != stage->formulation.layout_generation()) {  // other joints eliminated
    stage->solver.clear_warm_start();
    stage->layout = stage->formulation.layout_generation();
  }
  last_problem_ = &stage->problem;
  const auto t2 = Clock::now();
  qp::QpResult result = stage->solver.solve(stage->problem);
  auto t3 = Clock::now();
  double build_us = micros(evaluated, t2), qp_us = micros(t2, t3);

  output_.qp_status = result.status;
  output_.message.clear();
  output_.mode = ControlMode::Optimal;
  if (!solution_usable(result, stage->problem)) {
    output_.message = "QP " + qp::to_string(result.status) +
                      (result.message.empty() ? "" : " (" + stage->formulation.explain(result.message) + ")");
    const auto s0 = Clock::now();
    stage = &softened_;
    build_stage(*stage);
    const auto s1 = Clock::now();
    result = stage->solver.solve(stage->problem);
    t3 = Clock::now();
    build_us += micros(s0, s1);
    qp_us += micros(s1, t3);
    if (solution_usable(result, stage->problem)) {
      output_.mode = ControlMode::Softened;
      output_.message += "; softened QP solved";
    } else {
      output_.message += "; softened QP " + qp::to_string(result.status) +
                         (result.message.empty() ? "" : " (" + stage->formulation.explain(result.message) + ")") +
                         "; safe fallback torque";
    }
  }
  if (solution_usable(result, stage->problem)) {
    stage->formulation.unpack(result.x, output_.qdd, output_.contact_forces, output_.tau);
    output_.qp_iterations = result.iterations;
    output_.qp_direct_warm_start = result.direct_warm_start;
    output_.formulation = stage->formulation.variant();
  } else {
    safe_fallback(state);
  }
  output_.timings.build = build_us;
  output_.timings.qp = qp_us;
}

// The solver meets the torque rows to its tolerance only; project that round-off so the
// command is exactly admissible (and make any non-finite value impossible to send).
void WholeBodyController::send_admissible_torques() {
  for (int j = 0; j < model_.nu(); ++j) {
    double tau = output_.tau[j];
    if (!std::isfinite(tau)) tau = 0.0;
    output_.tau[j] = std::min(std::max(tau, torque_lower_[j]), torque_upper_[j]);
  }
}

}  // namespace wbtune::control
