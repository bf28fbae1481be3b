// Goldfarb-Idnani dual active-set method for the strictly convex dense QP of qp_problem.hpp.
//
// Why hand-written: for a QP of the size of the controller's earlier formulation (70 variables,
// 38 equalities, 100 inequalities, ~30 active, cold start) Debian's quadprog took about 1.6 ms
// and ALGLIB's dense IPM about 3.2 ms per solve on the development machine, while an Eigen KKT
// solve of that size took about 60 us (today's standing iCub QP is smaller, 50 variables and 6
// equalities with about 1 active side: `bench qp` times it, qp/random_qp.hpp). The controller solves one QP per control step (100 Hz - 1 kHz) inside a
// simulation that must run many times faster than real time, and consecutive QPs differ
// little, so a warm-started dense active-set method is the right tool.
//
// One concept in one file (over 500 lines): the method's state (the factorisation of the active
// set) and its steps (add, drop, the warm start) share private invariants and are read together.
//
// Method (Goldfarb & Idnani 1983). Every constraint is turned into one-sided form n'x >= b
// with multiplier u >= 0 and stationarity  H x + g = sum u_i n_i. With H = L L' and the
// active normals N (q columns), the solver keeps  L^-1 N = Q [R; 0]  through J = L^-T Q:
// the first q columns J1 span the active constraints, the rest J2 their H-orthogonal
// complement. The iterate is always the optimum of the QP restricted to the active set
// (dual feasible); a violated constraint p is added by moving along z = J2 J2' n_p in x and
// r = R^-1 J1' n_p in u, dropping an active constraint whenever its multiplier reaches zero
// first. Adding a constraint turns the columns of J2 with one Householder reflection, dropping
// one restores R's triangular form with Givens rotations (O(n^2) each), so H is factorised
// once per solve. The restricted optimum is finally recomputed from the factorisation with one
// step of iterative refinement, which keeps x accurate when H is badly conditioned (the
// controller's regularisation weights 1e-7..1e-9 make its H span about ten decades).
//
// Equalities are always active. A two-sided row is two one-sided constraints of which at most
// one is active; rows or bounds with lower == upper are equalities. Variable bounds use the
// unit structure of their normals (J' e_j is a row of J).
//
// Warm start, in two stages. (1) Direct: the QP restricted to the equalities plus the previous
// solve's active inequalities is solved in one factorisation of those normals (ActiveSetKkt);
// if its multipliers have the right signs and no other constraint is violated, that is the
// optimum and the solve ends there. In closed loop consecutive controller QPs nearly always
// share their active set, and building the dual method's factorisation (the inverse of the
// Cholesky factor, then one Householder step per active constraint) was most of the cost of
// a solve. (2) Otherwise the dual method starts from the same set: the constraints are added
// to its factorisation (skipping any that became linearly dependent), constraints with
// negative multipliers are dropped until the start is dual feasible, and the standard
// iteration continues. The optimum of a strictly convex QP is unique, so the answer equals a
// cold solve; the saving is the iterations spent rediscovering the active set. `iterations`
// counts add/drop steps of the main iteration only (neither start is an iteration).
#include "wbtune/qp/active_set_solver.hpp"

#include "wbtune/common/text.hpp"
#include "wbtune/qp/active_set_kkt.hpp"
#include "wbtune/qp/dense_cholesky.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

namespace wbtune::qp {

namespace {
enum class Source { EqualityRow, InequalityRow, VariableBound };

// One one-sided constraint  sign * (row of A_eq / C, or e_j) . x >= rhs.
struct Side {
  Source source;
  int index;
  double sign;
  double rhs;
  bool always_active;  // equalities: rows of A_eq and rows/bounds with lower == upper
  int key;             // identifies an inequality side across solves of equal dimensions
  double normal_norm;
};

// Matrices and lists kept between solves so that a solve of the same size allocates (almost)
// nothing.
struct Workspace {
  DenseCholesky cholesky;
  Eigen::MatrixXd J, R;
  Eigen::VectorXd u, x0, x, d, z, r, Cx, residual, v, w, row_norms;
  // Direct warm start: the candidate active set's normals and right-hand sides.
  ActiveSetKkt kkt;
  Eigen::MatrixXd normals;
  Eigen::VectorXd normal_rhs;
  std::vector<Side> sides, inequalities;
  std::vector<int> side_of_key, partner, active;
  std::vector<bool> is_active;
};
}  // namespace

struct ActiveSetSolver::WarmStart {
  Workspace workspace;
  int variables = -1;
  int equalities = -1;
  int inequalities = -1;
  bool has_lower_bounds = false;
  bool has_upper_bounds = false;
  std::vector<int> active_keys;  // stable keys (see Side::key) of the active inequalities, in order
  // The last solve ended on the active set it started from, so the next one tries the direct
  // start. After a change it is skipped once: in sequences whose active set keeps moving a
  // failed direct start would cost a factorisation of the whole set per solve for nothing.
  bool active_set_stable = true;
};

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// A new normal whose component outside the active span is below this fraction of its size is
// treated as linearly dependent on the active normals.
constexpr double kDependenceTolerance = 1e-10;

std::string describe_side(const Side& side) {
  std::ostringstream out;
  switch (side.source) {
    case Source::EqualityRow: out << "row " << side.index << " of A_eq"; break;
    case Source::InequalityRow:
      out << (side.sign > 0 ? "lower" : "upper") << " side of row " << side.index << " of C";
      break;
    case Source::VariableBound:
      out << (side.sign > 0 ? "lower" : "upper") << " bound of x[" << side.index << "]";
      break;
  }
  return out.str();
}

// ----- input validation: every problem is reported with the field and entry at fault -----

std::string first_non_finite_in(const Eigen::MatrixXd& m, const char* name) {
  if (std::isfinite(m.sum())) return {};  // fast path; a huge finite sum overflowing is rare
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j)
      if (!std::isfinite(m(i, j))) {
        std::ostringstream out;
        out << "row " << i << " of " << name << " has " << (std::isnan(m(i, j)) ? "NaN" : "inf")
            << " (column " << j << ")";
        return out.str();
      }
  return {};
}

std::string first_non_finite_entry(const Eigen::VectorXd& v, const char* name) {
  if (std::isfinite(v.sum())) return {};
  for (Eigen::Index i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i])) {
      std::ostringstream out;
      out << name << "[" << i << "] is " << (std::isnan(v[i]) ? "NaN" : "inf");
      return out.str();
    }
  return {};
}

std::string check_size(const char* name, Eigen::Index actual, Eigen::Index expected,
                       const char* why) {
  if (actual == expected) return {};
  std::ostringstream out;
  out << name << " has " << actual << " entries, expected " << expected << " (" << why << ")";
  return out.str();
}

std::string check_bounds(const char* lower_name, const Eigen::VectorXd& lower,
                         const char* upper_name, const Eigen::VectorXd& upper) {
  const Eigen::Index size = std::max(lower.size(), upper.size());
  for (Eigen::Index i = 0; i < size; ++i) {
    const double lo = lower.size() ? lower[i] : -kInfinity;
    const double hi = upper.size() ? upper[i] : kInfinity;
    // Valid pairs are the hot path (every solve checks every bound): no stream unless needed.
    if (lo <= hi && lo != kInfinity && hi != -kInfinity) continue;
    std::ostringstream out;
    if (std::isnan(lo)) out << lower_name << "[" << i << "] is NaN";
    else if (std::isnan(hi)) out << upper_name << "[" << i << "] is NaN";
    else if (lo == kInfinity) out << lower_name << "[" << i << "] is +inf (no point satisfies it)";
    else if (hi == -kInfinity) out << upper_name << "[" << i << "] is -inf (no point satisfies it)";
    else out << lower_name << "[" << i << "] = " << lo << " > " << upper_name << "[" << i << "] = " << hi;
    return out.str();
  }
  return {};
}

std::string validate(const QpProblem& p, const ActiveSetSettings& settings) {
  if (!(settings.tolerance > 0.0) || !std::isfinite(settings.tolerance))
    return "settings.tolerance = " + number_text(settings.tolerance) + ", expected a positive number";
  if (settings.max_iterations < 0)
    return "settings.max_iterations = " + std::to_string(settings.max_iterations) + ", expected >= 0";
  const Eigen::Index n = p.H.rows();
  if (n == 0) return "H is empty: a QP needs at least one variable";
  if (p.H.cols() != n) {
    std::ostringstream out;
    out << "H is " << p.H.rows() << " x " << p.H.cols() << ", expected a square matrix";
    return out.str();
  }
  std::string error;
  if (!(error = check_size("g", p.g.size(), n, "the number of variables, rows of H")).empty()) return error;
  if (p.A_eq.rows() > 0 && p.A_eq.cols() != n) {
    std::ostringstream out;
    out << "A_eq has " << p.A_eq.cols() << " columns, expected " << n << " (the number of variables)";
    return out.str();
  }
  if (!(error = check_size("b_eq", p.b_eq.size(), p.A_eq.rows(), "the rows of A_eq")).empty()) return error;
  if (p.C.rows() > 0 && p.C.cols() != n) {
    std::ostringstream out;
    out << "C has " << p.C.cols() << " columns, expected " << n << " (the number of variables)";
    return out.str();
  }
  if (!(error = check_size("c_lower", p.c_lower.size(), p.C.rows(), "the rows of C")).empty()) return error;
  if (!(error = check_size("c_upper", p.c_upper.size(), p.C.rows(), "the rows of C")).empty()) return error;
  if (p.x_lower.size() != 0 &&
      !(error = check_size("x_lower", p.x_lower.size(), n, "the number of variables, or empty")).empty())
    return error;
  if (p.x_upper.size() != 0 &&
      !(error = check_size("x_upper", p.x_upper.size(), n, "the number of variables, or empty")).empty())
    return error;
  if (!(error = first_non_finite_in(p.H, "H")).empty()) return error;
  if (!(error = first_non_finite_entry(p.g, "g")).empty()) return error;
  if (!(error = first_non_finite_in(p.A_eq, "A_eq")).empty()) return error;
  if (!(error = first_non_finite_entry(p.b_eq, "b_eq")).empty()) return error;
  if (!(error = first_non_finite_in(p.C, "C")).empty()) return error;
  if (!(error = check_bounds("c_lower", p.c_lower, "c_upper", p.c_upper)).empty()) return error;
  if (!(error = check_bounds("x_lower", p.x_lower, "x_upper", p.x_upper)).empty()) return error;
  // Only the lower triangle is factorised, so a non-symmetric H would silently become another QP.
  const double scale = std::max(1.0, p.H.cwiseAbs().maxCoeff());
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < i; ++j)
      if (std::abs(p.H(i, j) - p.H(j, i)) > 1e-9 * scale) {
        std::ostringstream out;
        out << "H is not symmetric: H(" << i << "," << j << ") = " << p.H(i, j) << " but H(" << j << ","
            << i << ") = " << p.H(j, i);
        return out.str();
      }
  return {};
}

// ----- the dual active-set iteration -----

class DualActiveSet {
 public:
  DualActiveSet(const QpProblem& problem, const ActiveSetSettings& settings, Workspace& ws)
      : p_(problem), tolerance_(settings.tolerance), n_(problem.variables()), cholesky_(ws.cholesky), J_(ws.J), R_(ws.R),
        u_(ws.u), x0_(ws.x0), x_(ws.x), d_(ws.d), z_(ws.z), r_(ws.r), Cx_(ws.Cx), residual_(ws.residual), v_(ws.v),
        w_(ws.w), row_norms_(ws.row_norms), kkt_(ws.kkt), normals_(ws.normals), normal_rhs_(ws.normal_rhs),
        sides_(ws.sides), inequalities_(ws.inequalities), side_of_key_(ws.side_of_key), partner_(ws.partner),
        is_active_(ws.is_active), active_(ws.active) {
    build_sides();
    const int sides = static_cast<int>(sides_.size());
    max_iterations_ = settings.max_iterations > 0 ? settings.max_iterations : 5 * (sides + n_) + 20;
  }

  QpResult solve(const ActiveSetSettings& settings, bool try_direct_start, const std::vector<int>* warm_keys,
                 std::vector<int>* active_keys_out) {
    QpResult result;
    result.x = Eigen::VectorXd::Zero(n_);
    result.y_eq = Eigen::VectorXd::Zero(p_.A_eq.rows());
    result.y_in = Eigen::VectorXd::Zero(p_.C.rows());
    result.y_x = Eigen::VectorXd::Zero(n_);
    if (!factorise(result)) return finish(result, QpStatus::NotConvex);

    if (try_direct_start && direct_start(warm_keys)) {
      result.direct_warm_start = true;
      return finish_optimal(result, active_keys_out);
    }
    prepare_dual_factorisation();
    if (!start(result, settings.warm_start ? warm_keys : nullptr)) return finish(result, QpStatus::Infeasible);

    int refinements = 0;
    for (;;) {
      const int p = most_violated();
      if (p < 0) {
        // Recompute the restricted optimum from the factorisation to remove the drift of the
        // incremental updates; if that uncovers a violation, keep iterating.
        if (refinements++ < 2) {
          restricted_optimum();
          if (most_violated() >= 0) continue;
        }
        break;
      }
      const QpStatus status = add_violated(p, result);
      if (status != QpStatus::Optimal) return finish(result, status);
    }
    return finish_optimal(result, active_keys_out);
  }

 private:
  int q() const { return static_cast<int>(active_.size()); }

  // The optimum is x_ with multipliers u_ on active_: copies them into the contract's form.
  QpResult& finish_optimal(QpResult& result, std::vector<int>* active_keys_out) {
    result.x = x_;
    for (int position = 0; position < q(); ++position) {
      const Side& side = sides_[static_cast<std::size_t>(active_[static_cast<std::size_t>(position)])];
      // u n = u sign row: move it to the left-hand side of the contract's stationarity.
      const double y = -u_[position] * side.sign;
      switch (side.source) {
        case Source::EqualityRow: result.y_eq[side.index] += y; break;
        case Source::InequalityRow: result.y_in[side.index] += y; break;
        case Source::VariableBound: result.y_x[side.index] += y; break;
      }
      if (active_keys_out && !side.always_active) active_keys_out->push_back(side.key);
    }
    return finish(result, QpStatus::Optimal);
  }

  void build_sides() {
    const int m_eq = static_cast<int>(p_.A_eq.rows());
    const int m_in = static_cast<int>(p_.C.rows());
    const bool lower_bounds = p_.x_lower.size() != 0;
    const bool upper_bounds = p_.x_upper.size() != 0;
    sides_.clear();
    inequalities_.clear();
    active_.clear();
    for (int i = 0; i < m_eq; ++i)
      sides_.push_back({Source::EqualityRow, i, 1.0, p_.b_eq[i], true, -1, p_.A_eq.row(i).norm()});
    auto add_two_sided = [&](Source source, int index, double lower, double upper, double norm, int key_base) {
      if (lower == upper) {
        sides_.push_back({source, index, 1.0, lower, true, -1, norm});
        return;
      }
      if (lower > -kInfinity) inequalities_.push_back({source, index, 1.0, lower, false, 2 * key_base, norm});
      if (upper < kInfinity) inequalities_.push_back({source, index, -1.0, -upper, false, 2 * key_base + 1, norm});
    };
    if (m_in > 0) row_norms_.noalias() = p_.C.rowwise().norm();
    for (int i = 0; i < m_in; ++i)
      add_two_sided(Source::InequalityRow, i, p_.c_lower[i], p_.c_upper[i], row_norms_[i], i);
    for (int j = 0; j < n_; ++j)
      add_two_sided(Source::VariableBound, j, lower_bounds ? p_.x_lower[j] : -kInfinity,
                    upper_bounds ? p_.x_upper[j] : kInfinity, 1.0, m_in + j);
    first_inequality_ = static_cast<int>(sides_.size());
    sides_.insert(sides_.end(), inequalities_.begin(), inequalities_.end());
    side_of_key_.assign(static_cast<std::size_t>(2 * (m_in + n_)), -1);
    for (int s = first_inequality_; s < static_cast<int>(sides_.size()); ++s)
      side_of_key_[static_cast<std::size_t>(sides_[static_cast<std::size_t>(s)].key)] = s;
    // The other side of the same row, to skip it while this side is active.
    partner_.assign(sides_.size(), -1);
    for (int s = first_inequality_; s < static_cast<int>(sides_.size()); ++s) {
      const int key = sides_[static_cast<std::size_t>(s)].key;
      partner_[static_cast<std::size_t>(s)] = side_of_key_[static_cast<std::size_t>(key ^ 1)];
    }
    is_active_.assign(sides_.size(), false);
  }

  bool factorise(QpResult& result) {
    bool ok = cholesky_.compute(p_.H);
    if (ok) {
      // A pivot at rounding level means H is singular (only semidefinite): the QP has no
      // unique solution and the dual method would divide by noise.
      const double threshold = n_ * std::numeric_limits<double>::epsilon() * p_.H.diagonal().cwiseAbs().maxCoeff();
      for (int i = 0; i < n_ && ok; ++i) {
        const double pivot = cholesky_.matrixL()(i, i) * cholesky_.matrixL()(i, i);
        if (!(pivot > threshold)) {
          ok = false;
          result.message = "H is not positive definite: Cholesky pivot " + std::to_string(i) + " is " +
                           number_text(pivot) + " (at or below rounding level)";
        }
      }
    } else {
      result.message = "H is not positive definite: its Cholesky factorisation failed";
    }
    if (!ok) return false;
    u_.setZero(n_ + 1);
    return true;
  }

  // The dual method's own factorisation, for an empty active set: J = L^-T (J J' = H^-1), R = 0.
  void prepare_dual_factorisation() {
    J_.setIdentity(n_, n_);
    cholesky_.matrixL().triangularView<Eigen::Lower>().transpose().solveInPlace(J_);
    R_.setZero(n_, n_);
    u_.setZero(n_ + 1);
    x0_ = -p_.g;
    cholesky_.solve_in_place(x0_);
    x_ = x0_;
    have_iterate_ = true;
    d_.resize(n_);
    z_.resize(n_);
    r_.resize(n_);
    v_.resize(n_);
    w_.resize(n_);
  }

  // Fast warm start: solves the QP restricted to the equalities plus the previous solve's
  // active inequalities in one go (ActiveSetKkt) and accepts it when that is the optimum:
  // every multiplier of an inequality >= 0 (dual feasible) and no inactive constraint
  // violated (primal feasible, the same test as the iteration's). Otherwise nothing is kept
  // and the dual method starts from the same set the usual way, so a wrong guess costs one
  // extra factorisation of the set, never a different answer.
  bool direct_start(const std::vector<int>* warm_keys) {
    for (int s = 0; s < first_inequality_; ++s) active_.push_back(s);
    if (warm_keys) {
      for (const int key : *warm_keys) {
        if (key < 0 || key >= static_cast<int>(side_of_key_.size())) continue;
        const int s = side_of_key_[static_cast<std::size_t>(key)];
        if (s < 0 || is_active_[static_cast<std::size_t>(s)]) continue;
        const int partner = partner_[static_cast<std::size_t>(s)];
        if (partner >= 0 && is_active_[static_cast<std::size_t>(partner)]) continue;
        is_active_[static_cast<std::size_t>(s)] = true;
        active_.push_back(s);
      }
    }
    const int q0 = q();
    bool accepted = q0 <= n_;
    if (accepted) {
      normals_.setZero(n_, q0);
      normal_rhs_.resize(q0);
      for (int k = 0; k < q0; ++k) {
        const Side& side = sides_[static_cast<std::size_t>(active_[static_cast<std::size_t>(k)])];
        switch (side.source) {
          case Source::EqualityRow: normals_.col(k) = side.sign * p_.A_eq.row(side.index).transpose(); break;
          case Source::InequalityRow: normals_.col(k) = side.sign * p_.C.row(side.index).transpose(); break;
          case Source::VariableBound: normals_(side.index, k) = side.sign; break;
        }
        normal_rhs_[k] = side.rhs;
      }
      accepted = kkt_.solve(cholesky_, p_.H, p_.g, normals_, normal_rhs_, kDependenceTolerance);
    }
    if (accepted) {
      for (int k = first_inequality_; k < q0 && accepted; ++k) accepted = kkt_.u()[k] >= 0.0;
    }
    if (accepted) {
      x_ = kkt_.x();
      have_iterate_ = true;
      accepted = most_violated() < 0;
    }
    if (accepted) {
      u_.head(q0) = kkt_.u();
      return true;
    }
    for (const int s : active_) is_active_[static_cast<std::size_t>(s)] = false;
    active_.clear();
    return false;
  }

  // n_s' v
  double normal_dot(const Side& s, const Eigen::VectorXd& v) const {
    switch (s.source) {
      case Source::EqualityRow: return s.sign * p_.A_eq.row(s.index).dot(v);
      case Source::InequalityRow: return s.sign * p_.C.row(s.index).dot(v);
      case Source::VariableBound: return s.sign * v[s.index];
    }
    return 0.0;
  }

  // d = J' n_s
  void project_normal(const Side& s) {
    switch (s.source) {
      case Source::EqualityRow: d_.noalias() = s.sign * (J_.transpose() * p_.A_eq.row(s.index).transpose()); break;
      case Source::InequalityRow: d_.noalias() = s.sign * (J_.transpose() * p_.C.row(s.index).transpose()); break;
      case Source::VariableBound: d_ = s.sign * J_.row(s.index).transpose(); break;
    }
  }

  bool dependent_on_active() const {
    const int q0 = q();
    return d_.tail(n_ - q0).norm() <= kDependenceTolerance * d_.norm();
  }

  // Reflects the part of d_ outside the active span onto its first entry with one Householder
  // reflection (the columns of J2 turn with it, which leaves J2 J2' unchanged) and appends d_
  // as the new column of R.
  void append_to_factorisation(int side, double multiplier) {
    const int q0 = q();
    const int m = n_ - q0;
    if (m > 1) {
      auto tail = d_.tail(m);
      const double alpha = tail.norm();
      const double beta = tail[0] > 0.0 ? -alpha : alpha;  // avoids cancellation in v[0]
      v_.head(m) = tail;
      v_[0] -= beta;
      const double vv = 2.0 * alpha * (alpha + std::abs(tail[0]));  // v'v
      if (vv > 0.0) {
        auto J2 = J_.rightCols(m);
        w_.noalias() = J2 * v_.head(m);
        J2.noalias() -= (2.0 / vv) * w_ * v_.head(m).transpose();
        tail.setZero();
        tail[0] = beta;
      }
    }
    R_.col(q0).head(q0 + 1) = d_.head(q0 + 1);
    active_.push_back(side);
    u_[q0] = multiplier;
    is_active_[static_cast<std::size_t>(side)] = true;
  }

  void rotate_columns(int i, int k, double c, double s) {
    double* a = J_.col(i).data();
    double* b = J_.col(k).data();
    for (int row = 0; row < n_; ++row) {
      const double ai = a[row], bk = b[row];
      a[row] = c * ai + s * bk;
      b[row] = -s * ai + c * bk;
    }
  }

  // Deletes column `position` of R and restores its triangular form with Givens rotations on
  // rows, turning the matching columns of J alike.
  void remove_from_factorisation(int position) {
    const int q0 = q();
    is_active_[static_cast<std::size_t>(active_[static_cast<std::size_t>(position)])] = false;
    for (int col = position; col < q0 - 1; ++col) {
      R_.col(col).head(col + 2) = R_.col(col + 1).head(col + 2);
      u_[col] = u_[col + 1];
    }
    for (int i = position; i < q0 - 1; ++i) {
      const double a = R_(i, i), b = R_(i + 1, i);
      if (b == 0.0) continue;
      const double h = std::sqrt(a * a + b * b), c = a / h, s = b / h;
      R_(i, i) = h;
      R_(i + 1, i) = 0.0;
      for (int col = i + 1; col < q0 - 1; ++col) {
        const double ri = R_(i, col), rk = R_(i + 1, col);
        R_(i, col) = c * ri + s * rk;
        R_(i + 1, col) = -s * ri + c * rk;
      }
      rotate_columns(i, i + 1, c, s);
    }
    R_.col(q0 - 1).setZero();
    R_.row(q0 - 1).setZero();
    active_.erase(active_.begin() + position);
  }

  // x and u of the QP restricted to the active set taken as equalities:
  //   w = R^-T (b_A - N' x0),  x = x0 + J1 w,  u = R^-1 w,
  // then one step of iterative refinement with the same factorisation: when H is badly
  // conditioned the unconstrained minimiser x0 can be orders of magnitude larger than x, and
  // the cancellation in x0 + J1 w would otherwise cost many digits.
  void restricted_optimum() {
    equality_constrained_step(x0_, true);
    const int q0 = q();
    if (q0 == 0) return;
    // Residuals of  H x + g = N u  and  N' x = b_A.
    residual_ = p_.H * x_ + p_.g;
    for (int i = 0; i < q0; ++i) add_normal(sides_[static_cast<std::size_t>(active_[static_cast<std::size_t>(i)])], -u_[i], residual_);
    Eigen::VectorXd dx0 = -residual_;
    cholesky_.solve_in_place(dx0);
    equality_constrained_step(dx0, false);
  }

  // With `from_scratch`, x = start + J1 w, u = w' for the right-hand sides b_A - N' start;
  // otherwise the same correction computed for the current residual b_A - N' x and added.
  void equality_constrained_step(const Eigen::VectorXd& start, bool from_scratch) {
    const int q0 = q();
    Eigen::VectorXd w(q0);
    for (int i = 0; i < q0; ++i) {
      const Side& s = sides_[static_cast<std::size_t>(active_[static_cast<std::size_t>(i)])];
      w[i] = s.rhs - normal_dot(s, from_scratch ? start : x_) - (from_scratch ? 0.0 : normal_dot(s, start));
    }
    if (from_scratch) x_ = start;
    else x_ += start;
    if (q0 == 0) return;
    const auto R = R_.topLeftCorner(q0, q0).triangularView<Eigen::Upper>();
    R.transpose().solveInPlace(w);
    x_.noalias() += J_.leftCols(q0) * w;
    R.solveInPlace(w);
    if (from_scratch) u_.head(q0) = w;
    else u_.head(q0) += w;
  }

  // v += a * n_s
  void add_normal(const Side& s, double a, Eigen::VectorXd& v) const {
    switch (s.source) {
      case Source::EqualityRow: v += (a * s.sign) * p_.A_eq.row(s.index).transpose(); break;
      case Source::InequalityRow: v += (a * s.sign) * p_.C.row(s.index).transpose(); break;
      case Source::VariableBound: v[s.index] += a * s.sign; break;
    }
  }

  // Starting active set: equalities, then (warm start) the previous active inequalities.
  bool start(QpResult& result, const std::vector<int>* warm_keys) {
    std::vector<int> dependent_equalities;
    for (int s = 0; s < first_inequality_; ++s) {
      project_normal(sides_[static_cast<std::size_t>(s)]);
      if (dependent_on_active()) dependent_equalities.push_back(s);
      else append_to_factorisation(s, 0.0);
    }
    if (warm_keys) {
      for (const int key : *warm_keys) {
        if (key < 0 || key >= static_cast<int>(side_of_key_.size())) continue;
        const int s = side_of_key_[static_cast<std::size_t>(key)];
        if (s < 0 || is_active_[static_cast<std::size_t>(s)] || q() == n_) continue;
        project_normal(sides_[static_cast<std::size_t>(s)]);
        if (!dependent_on_active()) append_to_factorisation(s, 0.0);
      }
    }
    restricted_optimum();
    // Dual feasibility of the start: drop the most negative inequality multiplier until none is.
    for (;;) {
      int worst = -1;
      for (int i = equality_count(); i < q(); ++i)
        if (u_[i] < 0.0 && (worst < 0 || u_[i] < u_[worst])) worst = i;
      if (worst < 0) break;
      remove_from_factorisation(worst);
      restricted_optimum();
    }
    for (const int s : dependent_equalities) {
      const Side& side = sides_[static_cast<std::size_t>(s)];
      const double residual = normal_dot(side, x_) - side.rhs;
      const double scale = std::abs(side.rhs) + side.normal_norm * std::max(1.0, x_.cwiseAbs().maxCoeff());
      if (std::abs(residual) > 100.0 * tolerance_ * scale) {
        std::ostringstream out;
        out << "the equality constraints are inconsistent: " << describe_side(side)
            << " is a linear combination of the other equalities but misses them by " << residual;
        result.message = out.str();
        return false;
      }
    }
    return true;
  }

  int equality_count() const {
    int count = 0;
    while (count < q() && sides_[static_cast<std::size_t>(active_[static_cast<std::size_t>(count)])].always_active) ++count;
    return count;
  }

  // The inactive inequality with the largest violation relative to its normal, or -1.
  int most_violated() {
    if (p_.C.rows() > 0) Cx_.noalias() = p_.C * x_;
    const double x_scale = std::max(1.0, x_.cwiseAbs().maxCoeff());
    int best = -1;
    double best_distance = 0.0;
    for (int s = first_inequality_; s < static_cast<int>(sides_.size()); ++s) {
      if (is_active_[static_cast<std::size_t>(s)]) continue;
      const int partner = partner_[static_cast<std::size_t>(s)];
      if (partner >= 0 && is_active_[static_cast<std::size_t>(partner)]) continue;
      const Side& side = sides_[static_cast<std::size_t>(s)];
      const double value = side.source == Source::InequalityRow ? Cx_[side.index] : x_[side.index];
      const double slack = side.sign * value - side.rhs;
      if (slack >= -tolerance_ * (std::abs(side.rhs) + side.normal_norm * x_scale)) continue;
      if (side.normal_norm == 0.0) return s;  // 0 >= positive: cannot be repaired, reported by the step
      const double distance = -slack / side.normal_norm;
      if (distance > best_distance) {
        best_distance = distance;
        best = s;
      }
    }
    return best;
  }

  // Makes side p active, with as many partial (drop) steps as needed.
  QpStatus add_violated(int p, QpResult& result) {
    const Side& side = sides_[static_cast<std::size_t>(p)];
    double u_new = 0.0;
    for (;;) {
      if (iterations_ >= max_iterations_) {
        result.message = "no optimum after " + std::to_string(iterations_) + " iterations (settings.max_iterations)";
        return QpStatus::MaxIterations;
      }
      ++iterations_;
      const int q0 = q();
      project_normal(side);
      const bool dependent = dependent_on_active();
      // r = R^-1 J1' n_p: how active multipliers change per unit of u_new.
      r_.head(q0) = d_.head(q0);
      if (q0 > 0) R_.topLeftCorner(q0, q0).triangularView<Eigen::Upper>().solveInPlace(r_.head(q0));
      double partial_step = kInfinity;
      int blocking = -1;
      for (int i = equality_count(); i < q0; ++i)
        if (r_[i] > 0.0) {
          const double t = u_[i] / r_[i];
          if (t < partial_step) {
            partial_step = t;
            blocking = i;
          }
        }
      double full_step = kInfinity;
      const double slack = normal_dot(side, x_) - side.rhs;
      if (!dependent) full_step = std::max(0.0, -slack / d_.tail(n_ - q0).squaredNorm());
      const double step = std::min(partial_step, full_step);
      if (step == kInfinity) {
        result.message = "the constraints are infeasible: " + describe_side(side) +
                         " cannot be satisfied together with the active constraints";
        return QpStatus::Infeasible;
      }
      if (q0 > 0) u_.head(q0) -= step * r_.head(q0);
      u_new += step;
      if (full_step < kInfinity) {
        z_.noalias() = J_.rightCols(n_ - q0) * d_.tail(n_ - q0);
        x_ += step * z_;
      }
      if (full_step <= partial_step) {
        // d_ still holds J' n_p for the current factorisation.
        append_to_factorisation(p, u_new);
        return QpStatus::Optimal;
      }
      remove_from_factorisation(blocking);
    }
  }

  QpResult& finish(QpResult& result, QpStatus status) {
    result.status = status;
    result.iterations = iterations_;
    if (status != QpStatus::Optimal && have_iterate_ && x_.allFinite()) result.x = x_;
    if (status == QpStatus::Optimal) result.message.clear();
    result.objective = 0.5 * result.x.dot(p_.H * result.x) + p_.g.dot(result.x);
    return result;
  }

  const QpProblem& p_;
  double tolerance_;
  int n_;
  int max_iterations_ = 0;
  int iterations_ = 0;
  bool have_iterate_ = false;  // x_ belongs to this solve (the workspace is reused)
  int first_inequality_ = 0;
  // References into the solver's Workspace.
  DenseCholesky& cholesky_;
  Eigen::MatrixXd &J_, &R_;
  Eigen::VectorXd &u_, &x0_, &x_, &d_, &z_, &r_, &Cx_, &residual_, &v_, &w_, &row_norms_;
  ActiveSetKkt& kkt_;
  Eigen::MatrixXd& normals_;
  Eigen::VectorXd& normal_rhs_;
  std::vector<Side>& sides_;  // equalities first, then the inequality sides
  std::vector<Side>& inequalities_;  // scratch for build_sides()
  std::vector<int>& side_of_key_;
  std::vector<int>& partner_;
  std::vector<bool>& is_active_;
  std::vector<int>& active_;  // side indices, equalities first
};

}  // namespace

ActiveSetSolver::ActiveSetSolver(ActiveSetSettings settings)
    : settings_(settings), warm_(std::make_shared<WarmStart>()) {}

void ActiveSetSolver::clear_warm_start() {
  warm_->variables = -1;
  warm_->active_keys.clear();
  warm_->active_set_stable = true;
}

QpResult ActiveSetSolver::solve(const QpProblem& problem) {
  const std::string invalid = validate(problem, settings_);
  if (!invalid.empty()) {
    QpResult result;
    result.status = QpStatus::InvalidInput;
    result.message = invalid;
    result.x = Eigen::VectorXd::Zero(std::max<Eigen::Index>(problem.H.rows(), 0));
    clear_warm_start();
    return result;
  }
  const bool dimensions_match = warm_->variables == problem.variables() &&
                                warm_->equalities == problem.A_eq.rows() &&
                                warm_->inequalities == problem.C.rows() &&
                                warm_->has_lower_bounds == (problem.x_lower.size() != 0) &&
                                warm_->has_upper_bounds == (problem.x_upper.size() != 0);
  if (!dimensions_match) warm_->active_keys.clear();  // the start is the equalities only
  DualActiveSet method(problem, settings_, warm_->workspace);
  std::vector<int> active_keys;
  const bool try_direct_start = settings_.warm_start && (!dimensions_match || warm_->active_set_stable);
  QpResult result = method.solve(settings_, try_direct_start, &warm_->active_keys, &active_keys);
  if (result.status == QpStatus::Optimal) {
    warm_->active_set_stable = result.direct_warm_start || active_keys == warm_->active_keys;
    warm_->variables = problem.variables();
    warm_->equalities = static_cast<int>(problem.A_eq.rows());
    warm_->inequalities = static_cast<int>(problem.C.rows());
    warm_->has_lower_bounds = problem.x_lower.size() != 0;
    warm_->has_upper_bounds = problem.x_upper.size() != 0;
    warm_->active_keys = std::move(active_keys);
  } else {
    clear_warm_start();
  }
  return result;
}

}  // namespace wbtune::qp
