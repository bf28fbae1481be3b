#include "wbtune/qp/random_qp.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/common/text.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

namespace wbtune::qp {

namespace {

Eigen::MatrixXd gaussian(int rows, int cols, std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  Eigen::MatrixXd m(rows, cols);
  for (int j = 0; j < cols; ++j)
    for (int i = 0; i < rows; ++i) m(i, j) = normal(rng);
  return m;
}

// Modified Gram-Schmidt, twice, on a Gaussian matrix (kept simple: n is small here).
Eigen::MatrixXd random_orthogonal(int n, std::mt19937_64& rng) {
  Eigen::MatrixXd Q = gaussian(n, n, rng);
  for (int pass = 0; pass < 2; ++pass)
    for (int j = 0; j < n; ++j) {
      for (int k = 0; k < j; ++k) Q.col(j) -= Q.col(k).dot(Q.col(j)) * Q.col(k);
      Q.col(j).normalize();
    }
  return Q;
}

}  // namespace

KnownOptimumQp make_known_optimum_qp(const RandomQpSpec& spec, std::mt19937_64& rng) {
  const int n = spec.variables;
  const int slots = spec.inequality_rows + spec.bounded_variables;
  const int chosen = spec.active + spec.weakly_active;
  if (n < 1 || spec.equalities < 0 || spec.inequality_rows < 0 || spec.bounded_variables < 0 ||
      spec.bounded_variables > n || spec.active < 0 || spec.weakly_active < 0 || chosen > slots ||
      spec.equalities + chosen > n || !(spec.condition >= 1.0))
    throw Error("RandomQpSpec: inconsistent sizes (variables " + std::to_string(n) + ", equalities " +
                std::to_string(spec.equalities) + ", rows " + std::to_string(spec.inequality_rows) + ", bounded " +
                std::to_string(spec.bounded_variables) + ", active " + std::to_string(chosen) + ", condition " +
                number_text(spec.condition) + ")");
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto between = [&](double a, double b) { return a + (b - a) * unit(rng); };
  constexpr double inf = std::numeric_limits<double>::infinity();

  KnownOptimumQp out;
  QpProblem& p = out.problem;
  out.x = Eigen::VectorXd::NullaryExpr(n, [&] { return between(-1.0, 1.0); });

  // H = Q diag(lambda) Q' with eigenvalues spread geometrically over the requested condition.
  const Eigen::MatrixXd Q = random_orthogonal(n, rng);
  Eigen::VectorXd lambda(n);
  for (int i = 0; i < n; ++i)
    lambda[i] = n == 1 ? 1.0 : std::pow(spec.condition, -static_cast<double>(i) / (n - 1));
  p.H = Q * lambda.asDiagonal() * Q.transpose();
  p.H = 0.5 * (p.H + p.H.transpose()).eval();

  p.A_eq = gaussian(spec.equalities, n, rng);
  p.b_eq = p.A_eq * out.x;
  out.y_eq = gaussian(spec.equalities, 1, rng).col(0);

  p.C = gaussian(spec.inequality_rows, n, rng);
  const Eigen::VectorXd Cx = p.C * out.x;
  p.c_lower.resize(spec.inequality_rows);
  p.c_upper.resize(spec.inequality_rows);
  out.y_in = Eigen::VectorXd::Zero(spec.inequality_rows);
  out.y_x = Eigen::VectorXd::Zero(n);
  if (spec.bounded_variables > 0) {
    p.x_lower = Eigen::VectorXd::Constant(n, -inf);
    p.x_upper = Eigen::VectorXd::Constant(n, inf);
  }

  // Which slots (rows of C, then bounded variables) are active, strongly or weakly.
  std::vector<int> order(static_cast<std::size_t>(slots));
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), rng);
  std::vector<int> role(static_cast<std::size_t>(slots), 0);  // 0 inactive, 1 active, 2 weakly active
  for (int k = 0; k < chosen; ++k) role[static_cast<std::size_t>(order[static_cast<std::size_t>(k)])] = k < spec.active ? 1 : 2;

  for (int slot = 0; slot < slots; ++slot) {
    const bool is_row = slot < spec.inequality_rows;
    const int index = is_row ? slot : n - spec.bounded_variables + (slot - spec.inequality_rows);
    const double value = is_row ? Cx[index] : out.x[index];
    const bool two_sided = !is_row || unit(rng) < spec.two_sided_fraction;
    const bool at_upper = unit(rng) < 0.5;
    double lower = -inf, upper = inf, y = 0.0;
    const int r = role[static_cast<std::size_t>(slot)];
    if (r == 0) {
      // Inactive: strictly inside, by a margin.
      if (two_sided || !at_upper) lower = value - between(0.2, 1.0);
      if (two_sided || at_upper) upper = value + between(0.2, 1.0);
    } else {
      const double magnitude = r == 1 ? between(0.5, 2.0) : 0.0;
      if (at_upper) {
        upper = value;
        if (two_sided) lower = value - between(0.5, 2.0);
        y = magnitude;
      } else {
        lower = value;
        if (two_sided) upper = value + between(0.5, 2.0);
        y = -magnitude;
      }
    }
    if (is_row) {
      p.c_lower[index] = lower;
      p.c_upper[index] = upper;
      out.y_in[index] = y;
    } else {
      p.x_lower[index] = lower;
      p.x_upper[index] = upper;
      out.y_x[index] = y;
    }
  }
  // Stationarity H x + g + A_eq' y_eq + C' y_in + y_x = 0 defines g.
  p.g = -(p.H * out.x + p.A_eq.transpose() * out.y_eq + p.C.transpose() * out.y_in + out.y_x);
  out.objective = 0.5 * out.x.dot(p.H * out.x) + p.g.dot(out.x);
  return out;
}

RandomQpSpec controller_sized_spec() {
  RandomQpSpec spec;
  spec.variables = 70;
  spec.equalities = 38;
  spec.inequality_rows = 100;
  spec.bounded_variables = 26;
  spec.active = 30;
  spec.two_sided_fraction = 0.5;
  spec.condition = 1e6;
  return spec;
}

std::vector<QpProblem> make_slowly_varying_sequence(const QpProblem& base, int steps, double g_amplitude,
                                                    double b_amplitude, double phase_step, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> phase(0.0, 6.283185307179586);
  const Eigen::VectorXd g_phase = Eigen::VectorXd::NullaryExpr(base.g.size(), [&] { return phase(rng); });
  const Eigen::VectorXd b_phase = Eigen::VectorXd::NullaryExpr(base.b_eq.size(), [&] { return phase(rng); });
  const double g_scale = g_amplitude * std::max(1e-12, base.g.cwiseAbs().maxCoeff());
  const double b_scale = b_amplitude * std::max(1.0, base.b_eq.size() ? base.b_eq.cwiseAbs().maxCoeff() : 0.0);
  std::vector<QpProblem> sequence;
  sequence.reserve(static_cast<std::size_t>(std::max(steps, 0)));
  for (int k = 0; k < steps; ++k) {
    QpProblem p = base;
    const double t = phase_step * k;
    for (Eigen::Index i = 0; i < p.g.size(); ++i) p.g[i] += g_scale * std::sin(t + g_phase[i]);
    for (Eigen::Index i = 0; i < p.b_eq.size(); ++i) p.b_eq[i] += b_scale * std::sin(t + b_phase[i]);
    sequence.push_back(std::move(p));
  }
  return sequence;
}

QpProblem make_controller_structured_qp(std::mt19937_64& rng, double task_acceleration) {
  constexpr int dofs = 32, joints = 26, wrench = 12;
  constexpr int n = dofs + joints + wrench;
  constexpr int qdd = 0, tau = dofs, f = dofs + joints;
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto gaussian = [&](int rows, int cols) {
    Eigen::MatrixXd m(rows, cols);
    for (int j = 0; j < cols; ++j)
      for (int i = 0; i < rows; ++i) m(i, j) = normal(rng);
    return m;
  };
  const double inf = std::numeric_limits<double>::infinity();

  QpProblem p;
  // Dynamics: M qdd + h = S' tau + Jc' f, with a well-conditioned random mass matrix.
  const Eigen::MatrixXd B = gaussian(dofs, dofs);
  const Eigen::MatrixXd M = B * B.transpose() / dofs + 0.2 * Eigen::MatrixXd::Identity(dofs, dofs);
  const Eigen::VectorXd h = 2.0 * gaussian(dofs, 1).col(0);
  const Eigen::MatrixXd Jc = 0.3 * gaussian(wrench, dofs);
  p.A_eq = Eigen::MatrixXd::Zero(dofs + 6, n);
  p.b_eq = Eigen::VectorXd::Zero(dofs + 6);
  p.A_eq.block(0, qdd, dofs, dofs) = M;
  p.A_eq.block(dofs - joints, tau, joints, joints) = -Eigen::MatrixXd::Identity(joints, joints);
  p.A_eq.block(0, f, dofs, wrench) = -Jc.transpose();
  p.b_eq.head(dofs) = -h;
  // The first foot does not accelerate: Jc1 qdd = -Jc1dot qd.
  p.A_eq.block(dofs, qdd, 6, dofs) = Jc.topRows(6);
  p.b_eq.tail(6) = 0.1 * gaussian(6, 1).col(0);

  // Inequalities: per foot fz >= 0, a friction pyramid |fx|, |fy| <= mu fz and a centre of
  // pressure box |tx|, |ty| <= d fz (wrench order fx fy fz tx ty tz); then joint acceleration
  // limits and random two-sided "Cartesian acceleration" limits.
  constexpr int rows = 100;
  p.C = Eigen::MatrixXd::Zero(rows, n);
  p.c_lower = Eigen::VectorXd::Constant(rows, -inf);
  p.c_upper = Eigen::VectorXd::Constant(rows, inf);
  const double mu = 0.5, d = 0.04;
  int row = 0;
  for (int foot = 0; foot < 2; ++foot) {
    const int w = f + 6 * foot;
    p.C(row, w + 2) = 1.0;
    p.c_lower[row++] = 0.0;
    for (int axis = 0; axis < 2; ++axis)
      for (double sign : {1.0, -1.0}) {
        p.C(row, w + axis) = sign;
        p.C(row, w + 2) = -mu;
        p.c_upper[row++] = 0.0;
        p.C(row, w + 3 + axis) = sign;
        p.C(row, w + 2) = -d;
        p.c_upper[row++] = 0.0;
      }
  }
  for (int j = 0; j < joints; ++j, ++row) {
    p.C(row, qdd + dofs - joints + j) = 1.0;
    p.c_lower[row] = -20.0;
    p.c_upper[row] = 20.0;
  }
  while (row < rows) {
    p.C.row(row).segment(qdd, dofs) = 0.3 * gaussian(1, dofs);
    const double limit = 3.0 + 5.0 * unit(rng);
    p.c_lower[row] = -limit;
    p.c_upper[row++] = limit;
  }
  p.x_lower = Eigen::VectorXd::Constant(n, -inf);
  p.x_upper = Eigen::VectorXd::Constant(n, inf);
  p.x_lower.segment(tau, joints).setConstant(-24.0);
  p.x_upper.segment(tau, joints).setConstant(24.0);

  // Objective: a 6-D hand task (weight 1), full posture (weight 1e-4), regularisation.
  const Eigen::MatrixXd J_hand = 0.5 * gaussian(6, dofs);
  const Eigen::VectorXd a_hand = task_acceleration * gaussian(6, 1).col(0);
  const Eigen::VectorXd a_posture = 2.0 * gaussian(joints, 1).col(0);
  Eigen::MatrixXd J_posture = Eigen::MatrixXd::Zero(joints, dofs);
  J_posture.rightCols(joints).setIdentity();
  p.H = Eigen::MatrixXd::Zero(n, n);
  p.g = Eigen::VectorXd::Zero(n);
  p.H.block(qdd, qdd, dofs, dofs) = J_hand.transpose() * J_hand + 1e-4 * J_posture.transpose() * J_posture;
  p.g.segment(qdd, dofs) = -(J_hand.transpose() * a_hand + 1e-4 * J_posture.transpose() * a_posture);
  p.H.diagonal().segment(qdd, dofs).array() += 1e-7;
  p.H.diagonal().segment(tau, joints).array() += 1e-8;
  p.H.diagonal().segment(f, wrench).array() += 1e-9;
  p.H = 0.5 * (p.H + p.H.transpose()).eval();
  return p;
}

}  // namespace wbtune::qp
