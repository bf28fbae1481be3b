#pragma once
// Torque-level whole-body controller (paper Sec. II-A): every control step, the tasks and
// contacts are evaluated at the measured state, stacked into one QP (whole_body_formulation),
// solved, and the actuator torques read off the solution.
//
// Failure handling: the output is never NaN and never outside the torque limits.
//  1. QP not Optimal (e.g. joint-limit braking impossible within the torque limits): the QP
//     is solved again with contact accelerations as stiff penalties and no joint-limit bounds
//     (always feasible: f = 0 and the forward dynamics of any admissible torque satisfy it).
//  2. That fails too: gravity compensation minus joint damping, clamped to the limits.
// The mode and the first QP's status are reported in ControlOutput; its message names the
// joints, actuators, contacts and constraint rows the solver's message refers to by index.
#include "wbtune/control/controller_settings.hpp"
#include "wbtune/control/robot_state.hpp"
#include "wbtune/control/sole_contact.hpp"
#include "wbtune/control/task.hpp"
#include "wbtune/control/whole_body_formulation.hpp"
#include "wbtune/qp/active_set_solver.hpp"

#include <chrono>
#include <memory>
#include <string>
#include <vector>

namespace wbtune::control {

enum class ControlMode {
  Optimal,       // the full QP was solved
  Softened,      // the softened QP was solved (fallback 1)
  SafeFallback,  // gravity compensation + damping (fallback 2)
};
std::string to_string(ControlMode mode);

struct TaskReport {
  std::string name;
  Eigen::VectorXd error, error_rate;  // reference minus current
};

struct ControlTimings {  // microseconds
  double model = 0.0;    // model::update + tasks + contacts
  double build = 0.0;    // QP assembly
  double qp = 0.0;       // solver (both solves when the fallback ran)
  double total = 0.0;
  double cpu_total = 0.0;  // thread CPU time of the whole step: unaffected by other processes
};

struct ControlOutput {
  double time = 0.0;
  Eigen::VectorXd tau;             // nu, actuator order of the robot model, within limits
  Eigen::VectorXd qdd;             // nv, planned accelerations (zero in SafeFallback)
  Eigen::VectorXd contact_forces;  // 3 per active contact point, world axes, contact order
  std::vector<TaskReport> tasks;   // same order as WholeBodyController::tasks()
  ControlMode mode = ControlMode::Optimal;
  qp::QpStatus qp_status = qp::QpStatus::Optimal;  // status of the first (full) QP
  Variant formulation = Variant::Reduced;           // variant of the QP that produced tau
  int qp_iterations = 0;                            // of the solve that produced tau
  bool qp_direct_warm_start = false;                // that solve reused the previous active set directly
  std::string message;  // why a fallback was used, naming the joints, contacts and rows at fault
  ControlTimings timings;
};

class WholeBodyController {
 public:
  explicit WholeBodyController(const model::RobotModel& model, ControllerSettings settings = {});

  // Adds a task and returns it typed, so the caller can keep a reference to set references
  // and weights; task names must be unique.
  template <class T>
  T& add_task(std::unique_ptr<T> task) {
    T& ref = *task;
    add_task_impl(std::move(task));
    return ref;
  }
  Task& task(const std::string& name);
  const std::vector<std::unique_ptr<Task>>& tasks() const { return tasks_; }

  SoleContact& add_contact(std::string name, const std::string& frame,
                           std::vector<Eigen::Vector3d> points = default_sole_points(), ContactParameters parameters = {});
  // Both soles of the robot description, named "left_sole" and "right_sole", with the
  // description's contact polygons (default_sole_points() for a sole that has none).
  void add_sole_contacts(ContactParameters parameters = {});
  void set_contact_active(const std::string& name, bool active);
  const std::vector<std::unique_ptr<SoleContact>>& contacts() const { return contacts_; }

  // A force the robot model does not contain but the controller should compensate, applied
  // at a point fixed on a frame, in world axes (e.g. the weight of a carried payload at its
  // centre of mass). Setting an existing name replaces it; a zero force removes its effect.
  void set_known_force(const std::string& name, const std::string& frame, const Eigen::Vector3d& offset,
                       const Eigen::Vector3d& force);
  // The weight of a payload of `mass` kg whose centre of mass is at `offset` in `frame`.
  void set_payload(const std::string& frame, const Eigen::Vector3d& offset, double mass);

  // Replaces the model's torque limits (e.g. the reference implementation's +-24 N m);
  // lower <= 0 <= upper is required so that zero torque is always admissible.
  void set_torque_limits(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper);
  const Eigen::VectorXd& torque_lower() const { return torque_lower_; }
  const Eigen::VectorXd& torque_upper() const { return torque_upper_; }

  // One control step. Throws Error for a state of the wrong size or with NaN/inf.
  const ControlOutput& compute(const RobotState& state, double time);

  // How the QP treats each active contact's chain: eliminated (the reduced formulation
  // substitutes 6 of its joint accelerations) or the general path (its sole rows stay
  // equalities), and why. Refreshes the layout if the contact set changed; the eliminated
  // joints of a chain longer than 6 are those chosen at the last compute().
  std::vector<ContactChain> contact_chains();
  // The same in one line per contact, for the command line and the benchmarks.
  std::string formulation_summary();

  const model::RobotModel& model() const { return model_; }
  // The first QP of the last compute() (e.g. to record it as test data).
  const qp::QpProblem& last_problem() const { return *last_problem_; }

 private:
  struct KnownForce {
    std::string name;
    model::Frame frame;
    Eigen::Vector3d offset, force;
  };
  struct Stage;
  void add_task_impl(std::unique_ptr<Task> task);
  void refresh_contact_set();
  // compute() in steps: model, tasks, contacts and known forces at `state`; the QP with its
  // fallbacks into output_ (mode, tau, qdd, forces, build/qp timings); torque clamping.
  void evaluate_at(const RobotState& state);
  void solve_with_fallbacks(const RobotState& state, std::chrono::steady_clock::time_point evaluated);
  void build_stage(Stage& stage);  // for a variant whose build() cannot fail
  void send_admissible_torques();
  static bool solution_usable(const qp::QpResult& result, const qp::QpProblem& problem);
  void safe_fallback(const RobotState& state);

  const model::RobotModel& model_;
  model::RobotData data_;
  ControllerSettings settings_;
  std::vector<std::unique_ptr<Task>> tasks_;
  std::vector<std::unique_ptr<SoleContact>> contacts_;
  std::vector<const SoleContact*> active_contacts_;
  bool contact_set_dirty_ = true;
  Eigen::VectorXd torque_lower_, torque_upper_;
  std::vector<KnownForce> known_forces_;
  Eigen::VectorXd known_generalised_force_;  // nv, sum of J' F over known_forces_
  model::Matrix6X known_force_jacobian_;
  // One formulation, problem and solver (with its own warm start) per variant.
  struct Stage {
    WholeBodyFormulation formulation;
    qp::QpProblem problem;
    qp::ActiveSetSolver solver;
    unsigned layout = 0;  // formulation.layout_generation() the solver's warm start belongs to
  };
  Stage reduced_, explicit_, softened_;
  const qp::QpProblem* last_problem_ = nullptr;
  ControlOutput output_;
};

}  // namespace wbtune::control
