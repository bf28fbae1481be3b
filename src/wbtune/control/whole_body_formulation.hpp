#pragma once
// Stacks tasks and constraints into one QP per control step.
//
// Torques are not decision variables: they are eliminated through the actuated rows of the
// dynamics, tau = (M qdd + h - passive - Jc' f) on each actuated dof divided by its gear,
// which leaves only the unactuated (floating-base) rows as equalities.
//
//   minimise    sum_tasks |A qdd - b|^2_W + reg_a |qdd|^2 + reg_tau |tau|^2 + reg_f |f|^2
//   subject to  unactuated rows of the dynamics            (equalities, 6 for a floating base)
//               J_sole qdd + Jdot_sole qd = -k v_sole       (6 per active sole)
//               tau_min <= tau(x) <= tau_max                 (nu two-sided rows)
//               f in linearised friction cone, f_n >= f_min  (faces + 1 one-sided rows per point)
//               joint-limit acceleration bounds on qdd (approach limits exponentially; variable
//               bounds on the kept accelerations, rows on eliminated ones)
//
// Three variants of the same problem (Variant):
//  * Explicit: x = [qdd (nv); f (3 per contact point, world axes)], sole accelerations as
//    equalities (62 variables, 18 equalities, 72 rows, 32 bounded variables for the standing
//    iCub).
//  * Reduced (default): the 6 sole-acceleration rows of a contact fix 6 accelerations of its
//    chain (the actuated dofs from the sole to the root) given the others: qdd_6 = -J_6^-1
//    (J_rest qdd_rest + drift). Substituting this removes 6 variables and 6 equalities per
//    sole (50 variables, 6 equalities, 84 rows, 20 bounded variables for the standing iCub),
//    which is what makes the solve fast; the optimum is the same. A chain of exactly 6 joints
//    (an iCub leg) is eliminated whole; of a longer chain the 6 joints whose 6 x 6 Jacobian
//    block is best conditioned are eliminated and the others stay variables (chosen at the
//    first build after resize() and again when that block's conditioning falls to a tenth of
//    what it was when chosen). A chain of fewer than 6 joints, or one sharing joints with
//    another active contact so that fewer than 6 are its own, keeps its sole rows as
//    equalities (contact_chains() says which and why). When a block is near singular
//    (straight knee) build() reports it and the controller uses Explicit.
//  * Softened (fallback): sole accelerations become stiff penalties and joint-limit bounds
//    are dropped, so the problem is always feasible.
// Every shape the shipped robots get (a fixed-base iCub: 32 variables, no equalities, 32 rows,
// 32 bounded variables), with the active-set sizes measured on their scenarios, is in
// qp::controller_qp_shapes() (wbtune/qp/random_qp.hpp), which `bench qp` times and
// test_qp_shapes checks against this class.
#include "wbtune/control/controller_settings.hpp"
#include "wbtune/control/sole_contact.hpp"
#include "wbtune/control/task.hpp"
#include "wbtune/qp/qp_problem.hpp"

#include <Eigen/LU>

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace wbtune::control {

enum class Variant { Explicit, Reduced, Softened };

// How a formulation treats one active contact's chain, for reports (controller summary).
struct ContactChain {
  std::string contact;
  std::vector<std::string> chain;              // its actuated joints, from the contact to the root
  bool eliminated = false;                     // Reduced: 6 of its accelerations are substituted
  std::vector<std::string> eliminated_joints;  // those 6 (empty until the first build chose them)
  std::string reason;                          // why not eliminated (empty when eliminated)
};

class WholeBodyFormulation {
 public:
  // Reads the actuation structure (one dof per actuator) from the model; throws Error otherwise.
  WholeBodyFormulation(const model::RobotModel& model, Variant variant);

  // Sizes `problem` for the active contacts; allocates, so call it when the contact set changes.
  void resize(const model::RobotModel& model, const std::vector<const SoleContact*>& active_contacts,
              const ControllerSettings& settings, qp::QpProblem& problem);

  // Fills `problem` for the state in `data` (model::update done, tasks and contacts updated).
  // No allocation. Returns false (problem unusable) only for Reduced when a leg block is near
  // singular.
  // `known_force` (nv) is a generalised force the robot model does not contain but the
  // controller knows of (e.g. a carried payload's weight): it joins S tau + Jc' f.
  bool build(const model::RobotData& data, const std::vector<std::unique_ptr<Task>>& tasks,
             const std::vector<const SoleContact*>& active_contacts, const ControllerSettings& settings,
             const Eigen::VectorXd& torque_lower, const Eigen::VectorXd& torque_upper,
             const Eigen::VectorXd& known_force, qp::QpProblem& problem);

  // Accelerations (nv), contact forces and actuator torques of a solution x of the last built problem.
  void unpack(const Eigen::VectorXd& x, Eigen::VectorXd& qdd, Eigen::VectorXd& forces, Eigen::VectorXd& tau) const;

  // One entry per active contact of the last resize(), in contact order.
  std::vector<ContactChain> contact_chains() const;
  // Changes whenever the meaning of the variables changes (resize(), or build() choosing other
  // joints to eliminate), so that a caller can drop a solver's warm start.
  unsigned layout_generation() const { return layout_generation_; }

  // Words for the entities of the last built problem: "the acceleration of joint r_elbow",
  // "the torque limit of r_elbow", "the acceleration row 'z' of contact left_sole", ...
  std::string describe_variable(int index) const;
  std::string describe_equality_row(int row) const;
  std::string describe_inequality_row(int row) const;
  // A solver message with its indices (x[i], row i of C / A_eq, column i, pivot i, c_lower[i],
  // ...) followed by what they are in this problem.
  std::string explain(const std::string& solver_message) const;

  Variant variant() const { return variant_; }
  const std::vector<int>& actuated_dofs() const { return actuated_dofs_; }
  const Eigen::VectorXd& actuator_gears() const { return gears_; }

 private:
  struct Elimination {
    int contact = -1;             // index in active_contacts
    std::vector<int> candidates;  // the chain dofs it may eliminate (>= 6, ascending)
    std::array<int, 6> dofs{};    // the 6 eliminated, ascending
    bool chosen = false;          // dofs chosen at a state (always true for 6 candidates)
    double chosen_rcond = 0.0;    // conditioning of their block when chosen
    int first_row = 0;            // their position in eliminated_
  };
  struct ContactLayout {  // what resize() saw of each active contact, for describe_*()
    std::string name;
    int points = 0, faces = 0;
    std::vector<int> chain;  // actuated dofs from the contact body to the root
    std::string reason;      // why its rows stay equalities (empty when eliminated)
  };

  // resize(), in two parts: which sole contacts eliminate a leg (Reduced) and the resulting
  // variable layout; then the problem and scratch sizes.
  void choose_eliminated_chains(const model::RobotModel& model, const std::vector<const SoleContact*>& active_contacts);
  // Why contact `ci` cannot eliminate its chain (empty if it can), and its own dofs.
  std::string elimination_obstacle(int ci, std::vector<int>& own) const;
  // kept_ / eliminated_ / first_row from eliminations_ (no allocation after resize()).
  void rebuild_layout();
  // Re-chooses the eliminated joints of chains longer than 6 where due; true if any changed.
  bool choose_best_conditioned_blocks(const std::vector<const SoleContact*>& active_contacts);
  // The 6 of e.candidates with the best conditioned block of J (exhaustive for short chains,
  // greedy column pivoting beyond); returns that block's reciprocal condition number.
  double select_best_block(Elimination& e, const model::Matrix6X& J);
  void size_problem_and_scratch(const std::vector<const SoleContact*>& active_contacts,
                                const ControllerSettings& settings, qp::QpProblem& problem);

  // build(), one method per step, in the order build() calls them: each reads the layout of
  // resize() and the scratch the steps before it filled.
  void check_resized_for(const std::vector<const SoleContact*>& active_contacts, const qp::QpProblem& problem) const;
  bool solve_eliminated_accelerations(const std::vector<const SoleContact*>& active_contacts,
                                      const ControllerSettings& settings);
  void stack_contact_point_jacobians(const std::vector<const SoleContact*>& active_contacts);
  void accumulate_cost_over_all_accelerations(const std::vector<std::unique_ptr<Task>>& tasks,
                                              const std::vector<const SoleContact*>& active_contacts,
                                              const ControllerSettings& settings);
  void write_cost_over_kept_accelerations(qp::QpProblem& problem);
  void express_torques_as_affine_map(const model::RobotData& data, const Eigen::VectorXd& known_force);
  void add_torque_and_force_regularisation(const ControllerSettings& settings, qp::QpProblem& problem);
  void write_equalities(const model::RobotData& data, const std::vector<const SoleContact*>& active_contacts,
                        const ControllerSettings& settings, const Eigen::VectorXd& known_force,
                        qp::QpProblem& problem);
  // Returns the first inequality row after the torque and friction rows.
  int write_torque_and_friction_rows(const std::vector<const SoleContact*>& active_contacts,
                                     const ControllerSettings& settings, const Eigen::VectorXd& torque_lower,
                                     const Eigen::VectorXd& torque_upper, qp::QpProblem& problem) const;
  void write_joint_limit_bounds(const model::RobotData& data, const ControllerSettings& settings, int first_row,
                                qp::QpProblem& problem) const;

  // A row over all nv accelerations written over the kept ones (r_kept + r_elim G) into
  // `reduced`; returns the constant part r_elim d0.
  template <class FullRow, class ReducedRow>
  double reduce_row(const FullRow& full_row, ReducedRow&& reduced) const;
  // Acceleration bounds of one dof from its position and velocity limits (infinite if none).
  void joint_acceleration_bounds(const mjData* d, int dof, const ControllerSettings& settings, double& lower,
                                 double& upper) const;

  Variant variant_;
  int nv_ = 0, nu_ = 0;
  std::vector<int> actuated_dofs_, unactuated_dofs_;
  Eigen::VectorXd gears_;
  std::vector<int> dof_qpos_;  // qpos address of each hinge/slide dof, -1 for others
  std::vector<int> dof_body_;  // body of each dof
  std::vector<std::string> dof_names_, actuator_names_;  // for describe_*()
  Eigen::VectorXd position_lower_, position_upper_, velocity_limit_;

  // Layout for the current contact set (resize()).
  int forces_ = 0;
  std::vector<int> kept_, eliminated_;  // dof indices; qdd_kept are the acceleration variables
  std::vector<Elimination> eliminations_;
  std::vector<int> equality_contacts_;  // active contacts written as equality rows
  int limit_rows_ = 0;                  // joint-limit rows for eliminated dofs
  bool torque_rows_ = false;            // the inequalities start with nu torque-limit rows
  std::vector<ContactLayout> contacts_;
  std::vector<char> is_eliminated_;     // per dof, scratch of rebuild_layout()
  unsigned layout_generation_ = 0;
  Eigen::MatrixXd selection_scratch_;   // 6 x longest candidate list, greedy selection

  // Scratch, sized in resize().
  Eigen::MatrixXd contact_jacobian_;  // (3 P) x nv
  Eigen::MatrixXd H_full_;            // nv x nv
  Eigen::VectorXd g_full_;            // nv
  Eigen::MatrixXd G_;                 // eliminated x kept: qdd_elim = G qdd_kept + d0
  Eigen::VectorXd d0_;
  Eigen::MatrixXd H_kd_, H_dd_;       // blocks of H_full_: kept x eliminated, eliminated x eliminated
  Eigen::MatrixXd HG_;                // kept x kept scratch
  Eigen::MatrixXd HddG_;              // eliminated x kept scratch
  Eigen::MatrixXd HddG_t_;            // its transpose
  Eigen::VectorXd torque_row_;        // n: one row of torque_map_, contiguous
  std::vector<Eigen::Index> nonzeros_;  // scratch of add_weighted_outer_product_lower
  Eigen::MatrixXd MP_;                // nv x kept: M P, the mass matrix over the kept accelerations
  Eigen::MatrixXd M_elim_;            // nv x eliminated: columns of M
  Eigen::VectorXd M_d0_;              // nv: M_elim d0
  Eigen::MatrixXd block6_;            // 6 x kept scratch
  Eigen::MatrixXd torque_map_;        // nu x n
  Eigen::VectorXd torque_offset_;     // nu
  Eigen::VectorXd full_rhs_;          // nv scratch
};

}  // namespace wbtune::control
