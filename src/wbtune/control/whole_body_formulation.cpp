// One concept in one file (over 500 lines): the controller's weighted QP for one control step,
// written row block by row block (dynamics, contacts, tasks, limits) in the layout the header
// describes; the blocks share one variable layout and are checked together (tests/control).
#include "wbtune/control/whole_body_formulation.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/control/zero_skipping_products.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <string_view>

namespace wbtune::control {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
// Below this reciprocal condition number a leg block is treated as singular (straight knee).
constexpr double kMinLegConditioning = 1e-6;
// A chain's chosen block is chosen again once its conditioning fell below this fraction.
constexpr double kReselectFraction = 0.1;
// Chains with more 6-subsets than this are chosen greedily (C(12, 6) = 924 are tried).
constexpr long kMaxExhaustiveSubsets = 1000;

using Matrix6 = Eigen::Matrix<double, 6, 6>;

Matrix6 block_of(const model::Matrix6X& J, const std::array<int, 6>& dofs) {
  Matrix6 block;
  for (int k = 0; k < 6; ++k) block.col(k) = J.col(dofs[static_cast<std::size_t>(k)]);
  return block;
}

// n choose 6, saturated above kMaxExhaustiveSubsets.
long subset_count(int n) {
  long count = 1;
  for (int k = 0; k < 6; ++k) {
    count = count * (n - k) / (k + 1);
    if (count > kMaxExhaustiveSubsets) return kMaxExhaustiveSubsets + 1;
  }
  return count;
}

int cone_row_count(const std::vector<const SoleContact*>& contacts) {
  int rows = 0;
  for (const SoleContact* c : contacts) rows += c->point_count() * (c->parameters().faces + 1);
  return rows;
}
}  // namespace

WholeBodyFormulation::WholeBodyFormulation(const model::RobotModel& model, Variant variant)
    : variant_(variant), nv_(model.nv()), nu_(model.nu()) {
  const Eigen::MatrixXd& S = model.actuation_selection();
  if (S.rows() != nv_ || S.cols() != nu_)
    throw Error("whole-body controller: actuation selection is " + std::to_string(S.rows()) + " x " +
                std::to_string(S.cols()) + ", expected nv x nu = " + std::to_string(nv_) + " x " + std::to_string(nu_));
  std::vector<int> actuators_on_dof(static_cast<std::size_t>(nv_), 0);
  gears_.resize(nu_);
  for (int j = 0; j < nu_; ++j) {
    int dof = -1;
    for (int i = 0; i < nv_; ++i) {
      if (S(i, j) == 0.0) continue;
      if (dof >= 0)
        throw Error("whole-body controller: actuator " + std::to_string(j) +
                    " drives more than one dof; only one-joint transmissions are supported");
      dof = i;
    }
    if (dof < 0) throw Error("whole-body controller: actuator " + std::to_string(j) + " drives no dof");
    if (++actuators_on_dof[static_cast<std::size_t>(dof)] > 1)
      throw Error("whole-body controller: dof " + std::to_string(dof) + " is driven by several actuators");
    actuated_dofs_.push_back(dof);
    gears_[j] = S(dof, j);
  }
  for (int i = 0; i < nv_; ++i)
    if (actuators_on_dof[static_cast<std::size_t>(i)] == 0) unactuated_dofs_.push_back(i);

  const mjModel* m = model.mj();
  dof_qpos_.assign(static_cast<std::size_t>(nv_), -1);
  for (int j = 0; j < m->njnt; ++j)
    if (m->jnt_type[j] == mjJNT_HINGE || m->jnt_type[j] == mjJNT_SLIDE)
      dof_qpos_[static_cast<std::size_t>(m->jnt_dofadr[j])] = m->jnt_qposadr[j];
  dof_body_.assign(m->dof_bodyid, m->dof_bodyid + nv_);
  dof_names_.assign(static_cast<std::size_t>(nv_), std::string());
  for (int j = 0; j < m->njnt; ++j) {
    const char* name = mj_id2name(m, mjOBJ_JOINT, j);
    const std::string joint = name ? name : "joint " + std::to_string(j);
    const int adr = m->jnt_dofadr[j];
    if (m->jnt_type[j] == mjJNT_FREE) {
      static const char* axes[] = {"x", "y", "z", "rx", "ry", "rz"};
      for (int k = 0; k < 6; ++k) dof_names_[static_cast<std::size_t>(adr + k)] = "floating base " + std::string(axes[k]);
    } else if (m->jnt_type[j] == mjJNT_BALL) {
      for (int k = 0; k < 3; ++k) dof_names_[static_cast<std::size_t>(adr + k)] = joint + " r" + std::string(1, "xyz"[k]);
    } else {
      dof_names_[static_cast<std::size_t>(adr)] = joint;
    }
  }
  for (int j = 0; j < nu_; ++j) {
    const int id = model.actuator_ids()[static_cast<std::size_t>(j)];
    const char* name = mj_id2name(m, mjOBJ_ACTUATOR, id);
    const std::string& joint = dof_names_[static_cast<std::size_t>(actuated_dofs_[static_cast<std::size_t>(j)])];
    actuator_names_.push_back(!name || joint == name ? joint : joint + " (actuator " + name + ")");
  }
  position_lower_ = model.position_lower();
  position_upper_ = model.position_upper();
  velocity_limit_ = model.velocity_limit();
}

void WholeBodyFormulation::resize(const model::RobotModel& model, const std::vector<const SoleContact*>& active_contacts,
                                  const ControllerSettings& settings, qp::QpProblem& problem) {
  forces_ = 0;
  for (const SoleContact* c : active_contacts) forces_ += 3 * c->point_count();
  choose_eliminated_chains(model, active_contacts);
  size_problem_and_scratch(active_contacts, settings, problem);
}

void WholeBodyFormulation::choose_eliminated_chains(const model::RobotModel& model,
                                                    const std::vector<const SoleContact*>& active_contacts) {
  const mjModel* m = model.mj();
  contacts_.clear();
  for (const SoleContact* c : active_contacts) {
    ContactLayout layout{c->name(), c->point_count(), c->parameters().faces, {}, {}};
    for (int body = c->frame().body_id; body > 0; body = m->body_parentid[body])
      for (int k = m->body_dofnum[body] - 1; k >= 0; --k) {
        const int dof = m->body_dofadr[body] + k;
        if (std::find(unactuated_dofs_.begin(), unactuated_dofs_.end(), dof) == unactuated_dofs_.end())
          layout.chain.push_back(dof);
      }
    contacts_.push_back(std::move(layout));
  }
  eliminations_.clear();
  equality_contacts_.clear();
  std::size_t longest = 0;
  for (int ci = 0; ci < static_cast<int>(active_contacts.size()); ++ci) {
    if (variant_ == Variant::Softened) continue;  // sole rows are penalties there
    std::vector<int> own;
    std::string& reason = contacts_[static_cast<std::size_t>(ci)].reason;
    reason = elimination_obstacle(ci, own);
    if (!reason.empty()) {
      equality_contacts_.push_back(ci);
      continue;
    }
    Elimination e;
    e.contact = ci;
    e.candidates = std::move(own);
    std::copy_n(e.candidates.begin(), 6, e.dofs.begin());
    e.chosen = e.candidates.size() == 6;
    longest = std::max(longest, e.candidates.size());
    eliminations_.push_back(std::move(e));
  }
  selection_scratch_.setZero(6, static_cast<Eigen::Index>(longest));
  is_eliminated_.assign(static_cast<std::size_t>(nv_), 0);
  kept_.reserve(static_cast<std::size_t>(nv_));
  eliminated_.reserve(static_cast<std::size_t>(nv_));
  rebuild_layout();
  ++layout_generation_;
}

std::string WholeBodyFormulation::elimination_obstacle(int ci, std::vector<int>& own) const {
  if (variant_ == Variant::Explicit) return "explicit variant: no chain is eliminated";
  const ContactLayout& contact = contacts_[static_cast<std::size_t>(ci)];
  const auto names = [&](const std::vector<int>& dofs) {
    std::string text;
    for (int d : dofs) text += (text.empty() ? "" : ", ") + dof_names_[static_cast<std::size_t>(d)];
    return text;
  };
  if (contact.chain.size() < 6)
    return "its chain has " + std::to_string(contact.chain.size()) + " actuated joints (" + names(contact.chain) +
           "), fewer than its 6 sole-acceleration rows: they stay equality rows";
  // Eliminated dofs must not appear in another contact's rows: each block is solved alone.
  std::string shared_with;
  for (int d : contact.chain) {
    bool shared = false;
    for (std::size_t other = 0; other < contacts_.size(); ++other) {
      const std::vector<int>& chain = contacts_[other].chain;
      if (static_cast<int>(other) == ci || std::find(chain.begin(), chain.end(), d) == chain.end()) continue;
      shared = true;
      if (shared_with.find("'" + contacts_[other].name + "'") == std::string::npos)
        shared_with += (shared_with.empty() ? "'" : ", '") + contacts_[other].name + "'";
    }
    if (!shared) own.push_back(d);
  }
  std::sort(own.begin(), own.end());
  if (own.size() < 6)
    return "only " + std::to_string(own.size()) + " of its " + std::to_string(contact.chain.size()) +
           " chain joints are its own (the others are shared with contact " + shared_with +
           "), fewer than its 6 sole-acceleration rows: they stay equality rows";
  return {};
}

void WholeBodyFormulation::rebuild_layout() {
  std::fill(is_eliminated_.begin(), is_eliminated_.end(), 0);
  eliminated_.clear();
  for (Elimination& e : eliminations_) {
    e.first_row = static_cast<int>(eliminated_.size());
    for (int d : e.dofs) {
      eliminated_.push_back(d);
      is_eliminated_[static_cast<std::size_t>(d)] = 1;
    }
  }
  kept_.clear();
  for (int d = 0; d < nv_; ++d)
    if (!is_eliminated_[static_cast<std::size_t>(d)]) kept_.push_back(d);
}

void WholeBodyFormulation::size_problem_and_scratch(const std::vector<const SoleContact*>& active_contacts,
                                                    const ControllerSettings& settings, qp::QpProblem& problem) {
  const int nk = static_cast<int>(kept_.size()), nd = static_cast<int>(eliminated_.size());
  const int n = nk + forces_;
  const int equalities = static_cast<int>(unactuated_dofs_.size()) + 6 * static_cast<int>(equality_contacts_.size());
  limit_rows_ = settings.joint_limits && variant_ != Variant::Softened ? nd : 0;
  torque_rows_ = settings.torque_limits;
  const int rows = (settings.torque_limits ? nu_ : 0) + cone_row_count(active_contacts) + limit_rows_;
  problem.H.setZero(n, n);
  problem.g.setZero(n);
  problem.A_eq.setZero(equalities, n);
  problem.b_eq.setZero(equalities);
  problem.C.setZero(rows, n);
  problem.c_lower.setZero(rows);
  problem.c_upper.setZero(rows);
  problem.x_lower.setConstant(n, -kInf);
  problem.x_upper.setConstant(n, kInf);
  contact_jacobian_.setZero(forces_, nv_);
  H_full_.setZero(nv_, nv_);
  g_full_.setZero(nv_);
  G_.setZero(nd, nk);
  d0_.setZero(nd);
  H_kd_.setZero(nk, nd);
  H_dd_.setZero(nd, nd);
  HG_.setZero(nk, nk);
  HddG_.setZero(nd, nk);
  HddG_t_.setZero(nk, nd);
  torque_row_.setZero(n);
  nonzeros_.reserve(static_cast<std::size_t>(n));
  MP_.setZero(nv_, nk);
  M_elim_.setZero(nv_, nd);
  M_d0_.setZero(nv_);
  block6_.setZero(6, nk);
  torque_map_.setZero(nu_, n);
  torque_offset_.setZero(nu_);
  full_rhs_.setZero(nv_);
}

bool WholeBodyFormulation::build(const model::RobotData& data, const std::vector<std::unique_ptr<Task>>& tasks,
                                 const std::vector<const SoleContact*>& active_contacts,
                                 const ControllerSettings& settings, const Eigen::VectorXd& torque_lower,
                                 const Eigen::VectorXd& torque_upper, const Eigen::VectorXd& known_force,
                                 qp::QpProblem& problem) {
  check_resized_for(active_contacts, problem);
  if (!solve_eliminated_accelerations(active_contacts, settings)) return false;
  stack_contact_point_jacobians(active_contacts);
  accumulate_cost_over_all_accelerations(tasks, active_contacts, settings);
  write_cost_over_kept_accelerations(problem);
  express_torques_as_affine_map(data, known_force);
  add_torque_and_force_regularisation(settings, problem);
  write_equalities(data, active_contacts, settings, known_force, problem);
  const int row = write_torque_and_friction_rows(active_contacts, settings, torque_lower, torque_upper, problem);
  write_joint_limit_bounds(data, settings, row, problem);
  return true;
}

void WholeBodyFormulation::check_resized_for(const std::vector<const SoleContact*>& active_contacts,
                                             const qp::QpProblem& problem) const {
  int points = 0;
  for (const SoleContact* c : active_contacts) points += c->point_count();
  if (problem.variables() != static_cast<int>(kept_.size()) + forces_ || 3 * points != forces_)
    throw Error("whole-body formulation: build() called with a contact set it was not resized for");
}

// Eliminated accelerations: qdd_elim = G qdd_kept + d0 (no rows unless Reduced). False when a
// leg block is near singular.
bool WholeBodyFormulation::solve_eliminated_accelerations(const std::vector<const SoleContact*>& active_contacts,
                                                          const ControllerSettings& settings) {
  if (choose_best_conditioned_blocks(active_contacts)) {
    rebuild_layout();
    ++layout_generation_;
  }
  const int nk = static_cast<int>(kept_.size());
  for (const Elimination& e : eliminations_) {
    const SoleContact& c = *active_contacts[static_cast<std::size_t>(e.contact)];
    const Eigen::PartialPivLU<Eigen::Matrix<double, 6, 6>> lu(block_of(c.frame_jacobian(), e.dofs));
    if (!(lu.rcond() > kMinLegConditioning)) return false;
    for (int k = 0; k < nk; ++k) block6_.col(k) = c.frame_jacobian().col(kept_[static_cast<std::size_t>(k)]);
    // In-place LU solve, so the hot path does not allocate.
    block6_ = lu.permutationP() * block6_;
    lu.matrixLU().triangularView<Eigen::UnitLower>().solveInPlace(block6_);
    lu.matrixLU().triangularView<Eigen::Upper>().solveInPlace(block6_);
    G_.middleRows(e.first_row, 6) = -block6_;
    const model::Vector6 target = -c.frame_drift() - settings.contact_velocity_gain * c.frame_velocity();
    d0_.segment<6>(e.first_row) = lu.solve(target);
  }
  return true;
}

bool WholeBodyFormulation::choose_best_conditioned_blocks(const std::vector<const SoleContact*>& active_contacts) {
  bool changed = false;
  for (Elimination& e : eliminations_) {
    if (e.candidates.size() == 6) continue;
    const model::Matrix6X& J = active_contacts[static_cast<std::size_t>(e.contact)]->frame_jacobian();
    // Hysteresis: a choice is kept until its block has lost 90 % of its conditioning, so the
    // layout (and the solver's warm start) does not flip between near-equal blocks.
    if (e.chosen && Eigen::PartialPivLU<Matrix6>(block_of(J, e.dofs)).rcond() >= kReselectFraction * e.chosen_rcond)
      continue;
    const std::array<int, 6> before = e.dofs;
    e.chosen_rcond = select_best_block(e, J);
    e.chosen = true;
    changed = changed || e.dofs != before;
  }
  return changed;
}

double WholeBodyFormulation::select_best_block(Elimination& e, const model::Matrix6X& J) {
  const int n = static_cast<int>(e.candidates.size());
  const auto candidate = [&](int i) { return e.candidates[static_cast<std::size_t>(i)]; };
  if (subset_count(n) <= kMaxExhaustiveSubsets) {
    std::array<int, 6> pick{0, 1, 2, 3, 4, 5}, dofs{};
    double best = -1.0;
    for (;;) {  // all 6-subsets in lexicographic order
      for (int k = 0; k < 6; ++k) dofs[static_cast<std::size_t>(k)] = candidate(pick[static_cast<std::size_t>(k)]);
      const double rcond = Eigen::PartialPivLU<Matrix6>(block_of(J, dofs)).rcond();
      if (rcond > best) {
        best = rcond;
        e.dofs = dofs;
      }
      int k = 5;
      while (k >= 0 && pick[static_cast<std::size_t>(k)] == n - 6 + k) --k;
      if (k < 0) return best;
      ++pick[static_cast<std::size_t>(k)];
      for (int j = k + 1; j < 6; ++j) pick[static_cast<std::size_t>(j)] = pick[static_cast<std::size_t>(j - 1)] + 1;
    }
  }
  // Greedy: repeatedly take the column with the largest part outside the span of those taken
  // (QR with column pivoting), a standard well-conditioned subset.
  auto& A = selection_scratch_;
  for (int i = 0; i < n; ++i) A.col(i) = J.col(candidate(i));
  for (int k = 0; k < 6; ++k) {
    int best = -1;
    for (int i = 0; i < n; ++i) {
      const bool taken = std::find(e.dofs.begin(), e.dofs.begin() + k, candidate(i)) != e.dofs.begin() + k;
      if (!taken && (best < 0 || A.col(i).squaredNorm() > A.col(best).squaredNorm())) best = i;
    }
    e.dofs[static_cast<std::size_t>(k)] = candidate(best);
    const Eigen::Vector<double, 6> q = A.col(best).normalized();
    for (int i = 0; i < n; ++i) A.col(i) -= q * q.dot(A.col(i));
  }
  std::sort(e.dofs.begin(), e.dofs.end());
  return Eigen::PartialPivLU<Matrix6>(block_of(J, e.dofs)).rcond();
}

template <class FullRow, class ReducedRow>
double WholeBodyFormulation::reduce_row(const FullRow& full_row, ReducedRow&& reduced) const {
  const int nk = static_cast<int>(kept_.size()), nd = static_cast<int>(eliminated_.size());
  for (int k = 0; k < nk; ++k) reduced[k] = full_row[kept_[static_cast<std::size_t>(k)]];
  double constant = 0.0;
  for (int i = 0; i < nd; ++i) {
    const double w = full_row[eliminated_[static_cast<std::size_t>(i)]];
    if (w == 0.0) continue;
    reduced += w * G_.row(i);
    constant += w * d0_[i];
  }
  return constant;
}

// Contact point Jacobians, stacked in the order of the force variables.
void WholeBodyFormulation::stack_contact_point_jacobians(const std::vector<const SoleContact*>& active_contacts) {
  int row = 0;
  for (const SoleContact* c : active_contacts) {
    contact_jacobian_.middleRows(row, 3 * c->point_count()) = c->point_jacobians();
    row += 3 * c->point_count();
  }
}

// The cost over all nv accelerations (H_full_, g_full_, both triangles).
void WholeBodyFormulation::accumulate_cost_over_all_accelerations(const std::vector<std::unique_ptr<Task>>& tasks,
                                                                  const std::vector<const SoleContact*>& active_contacts,
                                                                  const ControllerSettings& settings) {
  H_full_.setZero();
  g_full_.setZero();
  for (const auto& task : tasks) task->accumulate(H_full_, g_full_);  // lower triangles
  H_full_.diagonal().array() += settings.acceleration_regularisation;
  if (variant_ == Variant::Softened) {
    for (const SoleContact* c : active_contacts) {
      const model::Vector6 target = -c->frame_drift() - settings.contact_velocity_gain * c->frame_velocity();
      H_full_.noalias() += settings.softened_contact_weight * (c->frame_jacobian().transpose() * c->frame_jacobian());
      g_full_.noalias() -= settings.softened_contact_weight * (c->frame_jacobian().transpose() * target);
    }
  }
  mirror_lower_triangle(H_full_);
}

// P' H P with P = [I; G] (kept rows, eliminated rows): H_kk + H_kd G + G' H_dk + G' H_dd G,
// into the kept-acceleration block of problem.H (and g); the force blocks are cleared.
// The blocks are gathered first so that the products run on contiguous columns; G only has
// the floating-base columns (a foot's Jacobian involves the base and its own leg only).
void WholeBodyFormulation::write_cost_over_kept_accelerations(qp::QpProblem& problem) {
  const int nk = static_cast<int>(kept_.size()), nd = static_cast<int>(eliminated_.size());
  problem.g.setZero();
  auto H_y = problem.H.topLeftCorner(nk, nk);
  auto g_y = problem.g.head(nk);
  for (int b = 0; b < nk; ++b) {
    const int kb = kept_[static_cast<std::size_t>(b)];
    for (int a = 0; a < nk; ++a) H_y(a, b) = H_full_(kept_[static_cast<std::size_t>(a)], kb);
  }
  full_rhs_ = g_full_;
  if (nd > 0) {
    for (int i = 0; i < nd; ++i) {
      const int di = eliminated_[static_cast<std::size_t>(i)];
      for (int a = 0; a < nk; ++a) H_kd_(a, i) = H_full_(kept_[static_cast<std::size_t>(a)], di);
      for (int j = 0; j < nd; ++j) H_dd_(j, i) = H_full_(eliminated_[static_cast<std::size_t>(j)], di);
      full_rhs_ += H_full_.col(di) * d0_[i];
    }
    HG_.setZero();
    add_product_skipping_zeros(HG_, H_kd_, G_);
    H_y += HG_ + HG_.transpose();
    HddG_.setZero();
    add_product_skipping_zeros(HddG_, H_dd_, G_);
    HddG_t_ = HddG_.transpose();
    add_product_skipping_zeros(H_y, HddG_t_, G_);  // (H_dd G)' G = G' H_dd G
  }
  for (int k = 0; k < nk; ++k) g_y[k] = full_rhs_[kept_[static_cast<std::size_t>(k)]];
  for (int i = 0; i < nd; ++i) g_y.noalias() += full_rhs_[eliminated_[static_cast<std::size_t>(i)]] * G_.row(i).transpose();
  problem.H.rightCols(forces_).setZero();
  problem.H.bottomLeftCorner(forces_, nk).setZero();
}

// Torques as an affine function of x, tau = torque_map_ x + torque_offset_: actuated rows of
// M qdd + h - passive - known - Jc' f over the gears, with M qdd = M P y + M_elim d0
// (MP = M_kept + M_elim G).
void WholeBodyFormulation::express_torques_as_affine_map(const model::RobotData& data,
                                                         const Eigen::VectorXd& known_force) {
  const int nk = static_cast<int>(kept_.size()), nd = static_cast<int>(eliminated_.size());
  const Eigen::MatrixXd& M = data.mass_matrix;
  const Eigen::VectorXd& h = data.bias_forces;
  const Eigen::VectorXd& passive = data.passive_forces;
  for (int k = 0; k < nk; ++k) MP_.col(k) = M.col(kept_[static_cast<std::size_t>(k)]);
  M_d0_.setZero();
  if (nd > 0) {
    for (int i = 0; i < nd; ++i) M_elim_.col(i) = M.col(eliminated_[static_cast<std::size_t>(i)]);
    add_product_skipping_zeros(MP_, M_elim_, G_);
    M_d0_.noalias() = M_elim_ * d0_;
  }
  for (int j = 0; j < nu_; ++j) {
    const int dof = actuated_dofs_[static_cast<std::size_t>(j)];
    const double inv_gear = 1.0 / gears_[j];
    torque_map_.row(j).head(nk) = inv_gear * MP_.row(dof);
    if (forces_ > 0) torque_map_.row(j).tail(forces_) = -inv_gear * contact_jacobian_.col(dof).transpose();
    torque_offset_[j] = inv_gear * (h[dof] - passive[dof] - known_force[dof] + M_d0_[dof]);
  }
}

// reg_tau |tau|^2 and reg_f |f|^2 added to the cost; problem.H is complete (mirrored) after.
void WholeBodyFormulation::add_torque_and_force_regularisation(const ControllerSettings& settings,
                                                               qp::QpProblem& problem) {
  if (settings.torque_regularisation > 0.0) {
    // T' T over the rows of T, lower triangle only (mirrored below): a torque depends on the
    // accelerations of its own branch of the tree and the base, so the rows are sparse.
    for (int j = 0; j < nu_; ++j) {
      torque_row_ = torque_map_.row(j).transpose();
      add_weighted_outer_product_lower(problem.H, torque_row_, settings.torque_regularisation, nonzeros_);
    }
    problem.g.noalias() += settings.torque_regularisation * (torque_map_.transpose() * torque_offset_);
  }
  if (forces_ > 0) problem.H.diagonal().tail(forces_).array() += settings.force_regularisation;
  mirror_lower_triangle(problem.H);
}

// Equalities: unactuated dynamics rows  M_u qdd - Jc_u' f = passive_u + known_u - h_u, then
// the sole accelerations of the contacts that were not eliminated.
void WholeBodyFormulation::write_equalities(const model::RobotData& data,
                                            const std::vector<const SoleContact*>& active_contacts,
                                            const ControllerSettings& settings, const Eigen::VectorXd& known_force,
                                            qp::QpProblem& problem) {
  const int nk = static_cast<int>(kept_.size());
  const Eigen::VectorXd& h = data.bias_forces;
  const Eigen::VectorXd& passive = data.passive_forces;
  int eq = 0;
  for (const int dof : unactuated_dofs_) {
    problem.A_eq.row(eq).head(nk) = MP_.row(dof);
    if (forces_ > 0) problem.A_eq.row(eq).tail(forces_) = -contact_jacobian_.col(dof).transpose();
    problem.b_eq[eq] = passive[dof] + known_force[dof] - h[dof] - M_d0_[dof];
    ++eq;
  }
  for (const int ci : equality_contacts_) {
    const SoleContact& c = *active_contacts[static_cast<std::size_t>(ci)];
    const model::Vector6 target = -c.frame_drift() - settings.contact_velocity_gain * c.frame_velocity();
    for (int r = 0; r < 6; ++r) {
      const double constant = reduce_row(c.frame_jacobian().row(r), problem.A_eq.row(eq).head(nk));
      problem.b_eq[eq] = target[r] - constant;
      ++eq;
    }
  }
}

// Inequality rows: torque limits, then the friction cone and minimum normal force of each point.
int WholeBodyFormulation::write_torque_and_friction_rows(const std::vector<const SoleContact*>& active_contacts,
                                                         const ControllerSettings& settings,
                                                         const Eigen::VectorXd& torque_lower,
                                                         const Eigen::VectorXd& torque_upper,
                                                         qp::QpProblem& problem) const {
  int row = 0;
  if (settings.torque_limits) {
    problem.C.topRows(nu_) = torque_map_;
    problem.c_lower.head(nu_) = torque_lower - torque_offset_;
    problem.c_upper.head(nu_) = torque_upper - torque_offset_;
    row = nu_;
  }
  int force = static_cast<int>(kept_.size());
  for (const SoleContact* c : active_contacts) {
    const int faces = c->parameters().faces;
    for (int p = 0; p < c->point_count(); ++p) {
      problem.C.block(row, force, faces + 1, 3) = c->cone_rows();
      problem.c_lower.segment(row, faces).setConstant(-kInf);
      problem.c_upper.segment(row, faces).setZero();
      problem.c_lower[row + faces] = c->parameters().min_normal_force;
      problem.c_upper[row + faces] = kInf;
      row += faces + 1;
      force += 3;
    }
  }
  return row;
}

// A joint may approach a limit no faster than exponentially with time constant tau: its
// velocity is steered towards (limit - q) / tau within tau / 4. Critically damped (no
// overshoot, unlike the bound  q + qd h + qdd h^2 / 2 <= limit, which lets the joint arrive
// with speed and measurably overshot by 1 degree at 100 Hz), and robust to the zero-order
// hold as long as the control period is below tau / 4.
void WholeBodyFormulation::joint_acceleration_bounds(const mjData* d, int dof, const ControllerSettings& settings,
                                                     double& lower, double& upper) const {
  const double tau = settings.limit_horizon, response = 0.25 * settings.limit_horizon;
  lower = -kInf;
  upper = kInf;
  const int qadr = dof_qpos_[static_cast<std::size_t>(dof)];
  if (qadr < 0) return;
  const double q = d->qpos[qadr], v = d->qvel[dof];
  if (std::isfinite(position_lower_[dof])) lower = ((position_lower_[dof] - q) / tau - v) / response;
  if (std::isfinite(position_upper_[dof])) upper = ((position_upper_[dof] - q) / tau - v) / response;
  const double vmax = velocity_limit_[dof];
  if (std::isfinite(vmax)) {
    const double vel_lower = (-vmax - v) / response, vel_upper = (vmax - v) / response;
    // The two limits conflict only when already past one of them; the position limit is
    // the one that protects the hardware, so it wins.
    if (std::max(lower, vel_lower) <= std::min(upper, vel_upper)) {
      lower = std::max(lower, vel_lower);
      upper = std::min(upper, vel_upper);
    }
  }
}

// Joint limits as acceleration bounds over the horizon: variable bounds on kept dofs, rows
// (from `first_row` on) on eliminated ones. Without joint limits the bounds are infinite.
void WholeBodyFormulation::write_joint_limit_bounds(const model::RobotData& data, const ControllerSettings& settings,
                                                    int first_row, qp::QpProblem& problem) const {
  problem.x_lower.setConstant(-kInf);
  problem.x_upper.setConstant(kInf);
  if (!settings.joint_limits || variant_ == Variant::Softened) return;
  const int nk = static_cast<int>(kept_.size());
  const mjData* d = data.mj();
  for (int k = 0; k < nk; ++k)
    joint_acceleration_bounds(d, kept_[static_cast<std::size_t>(k)], settings, problem.x_lower[k], problem.x_upper[k]);
  int row = first_row;
  for (int i = 0; i < limit_rows_; ++i) {
    double lower = 0.0, upper = 0.0;
    joint_acceleration_bounds(d, eliminated_[static_cast<std::size_t>(i)], settings, lower, upper);
    problem.C.row(row).head(nk) = G_.row(i);
    problem.c_lower[row] = lower - d0_[i];
    problem.c_upper[row] = upper - d0_[i];
    ++row;
  }
}

void WholeBodyFormulation::unpack(const Eigen::VectorXd& x, Eigen::VectorXd& qdd, Eigen::VectorXd& forces,
                                  Eigen::VectorXd& tau) const {
  const int nk = static_cast<int>(kept_.size());
  for (int k = 0; k < nk; ++k) qdd[kept_[static_cast<std::size_t>(k)]] = x[k];
  for (std::size_t i = 0; i < eliminated_.size(); ++i) {
    const auto r = static_cast<Eigen::Index>(i);
    qdd[eliminated_[i]] = G_.row(r).dot(x.head(nk)) + d0_[r];
  }
  forces = x.tail(forces_);
  tau.noalias() = torque_map_ * x;
  tau += torque_offset_;
}

// ----- reports: which chains are eliminated, and words for variables and rows -----

std::vector<ContactChain> WholeBodyFormulation::contact_chains() const {
  std::vector<ContactChain> chains;
  for (std::size_t ci = 0; ci < contacts_.size(); ++ci) {
    ContactChain chain;
    chain.contact = contacts_[ci].name;
    for (int d : contacts_[ci].chain) chain.chain.push_back(dof_names_[static_cast<std::size_t>(d)]);
    chain.reason = variant_ == Variant::Softened ? "softened variant: sole rows are penalties" : contacts_[ci].reason;
    for (const Elimination& e : eliminations_) {
      if (e.contact != static_cast<int>(ci)) continue;
      chain.eliminated = true;
      if (e.chosen)
        for (int d : e.dofs) chain.eliminated_joints.push_back(dof_names_[static_cast<std::size_t>(d)]);
    }
    chains.push_back(std::move(chain));
  }
  return chains;
}

std::string WholeBodyFormulation::describe_variable(int index) const {
  const int nk = static_cast<int>(kept_.size());
  if (index < 0 || index >= nk + forces_) return "variable " + std::to_string(index) + " (out of range)";
  if (index < nk) {
    const int dof = kept_[static_cast<std::size_t>(index)];
    const std::string& name = dof_names_[static_cast<std::size_t>(dof)];
    return "the acceleration of " + (name.rfind("floating base", 0) == 0 ? name : "joint " + name);
  }
  int force = index - nk;
  for (const ContactLayout& c : contacts_) {
    if (force < 3 * c.points)
      return "the contact force (world " + std::string(1, "xyz"[force % 3]) + ") of point " +
             std::to_string(force / 3) + " of contact " + c.name;
    force -= 3 * c.points;
  }
  return "variable " + std::to_string(index);
}

std::string WholeBodyFormulation::describe_equality_row(int row) const {
  const int base_rows = static_cast<int>(unactuated_dofs_.size());
  if (row >= 0 && row < base_rows)
    return "the dynamics row of unactuated dof " + dof_names_[static_cast<std::size_t>(unactuated_dofs_[static_cast<std::size_t>(row)])];
  const int k = (row - base_rows) / 6;
  if (row < 0 || k >= static_cast<int>(equality_contacts_.size())) return "equality row " + std::to_string(row);
  static const char* axes[] = {"x", "y", "z", "rx", "ry", "rz"};
  return "the acceleration row '" + std::string(axes[(row - base_rows) % 6]) + "' of contact " +
         contacts_[static_cast<std::size_t>(equality_contacts_[static_cast<std::size_t>(k)])].name;
}

std::string WholeBodyFormulation::describe_inequality_row(int row) const {
  int r = row;
  if (torque_rows_) {
    if (r >= 0 && r < nu_) return "the torque limit of " + actuator_names_[static_cast<std::size_t>(r)];
    r -= nu_;
  }
  for (const ContactLayout& c : contacts_) {
    const int per_point = c.faces + 1;
    if (r >= 0 && r < c.points * per_point) {
      const int point = r / per_point, face = r % per_point;
      if (face == c.faces) return "the minimum normal force of contact " + c.name + " point " + std::to_string(point);
      return "friction cone face " + std::to_string(face) + " of contact " + c.name + " point " + std::to_string(point);
    }
    r -= c.points * per_point;
  }
  if (r >= 0 && r < limit_rows_) {
    const std::string& joint = dof_names_[static_cast<std::size_t>(eliminated_[static_cast<std::size_t>(r)])];
    for (const Elimination& e : eliminations_)
      if (r >= e.first_row && r < e.first_row + 6)
        return "the joint limit of " + joint + " (its acceleration is eliminated through contact " +
               contacts_[static_cast<std::size_t>(e.contact)].name + ")";
  }
  return "inequality row " + std::to_string(row);
}

// Each "<before>N<after>" in the message gets the words for N appended (or, for x[N], put
// in its place: "x[18]" means nothing to a reader of a trial log).
std::string WholeBodyFormulation::explain(const std::string& message) const {
  struct Pattern {
    std::string_view before, after;
    int kind;  // 0 variable, 1 equality row, 2 inequality row, 3 variable bound (joint limit)
    bool replace;
  };
  static constexpr Pattern patterns[] = {
      {"row ", " of A_eq", 1, false}, {"row ", " of C", 2, false},    {"bound of x[", "]", 3, true},
      {"x[", "]", 0, true},
      {"(column ", ")", 0, false},    {"pivot ", " ", 0, false},      {"x_lower[", "]", 0, false},
      {"x_upper[", "]", 0, false},    {"c_lower[", "]", 2, false},    {"c_upper[", "]", 2, false},
      {"b_eq[", "]", 1, false}};
  std::string out;
  std::size_t pos = 0;
  while (pos < message.size()) {
    bool matched = false;
    for (const Pattern& p : patterns) {
      if (message.compare(pos, p.before.size(), p.before) != 0) continue;
      if (pos > 0 && (std::isalnum(static_cast<unsigned char>(message[pos - 1])) || message[pos - 1] == '_')) continue;
      std::size_t end = pos + p.before.size();
      while (end < message.size() && std::isdigit(static_cast<unsigned char>(message[end]))) ++end;
      const std::size_t digits = end - pos - p.before.size();
      if (digits == 0 || digits > 9 || message.compare(end, p.after.size(), p.after) != 0) continue;
      const int index = std::stoi(message.substr(pos + p.before.size(), digits));
      const std::string words = p.kind == 1   ? describe_equality_row(index)
                                : p.kind == 2 ? describe_inequality_row(index)
                                : p.kind == 3 ? "joint-limit bound on " + describe_variable(index)
                                              : describe_variable(index);
      const std::string original = message.substr(pos, end + p.after.size() - pos);
      out += p.replace ? words + " (variable " + std::to_string(index) + ")" : original + " [" + words + "]";
      pos = end + p.after.size();
      matched = true;
      break;
    }
    if (!matched) out += message[pos++];
  }
  return out;
}

}  // namespace wbtune::control
