#include "wbtune/qp/random_qp.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/common/text.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>
#include <utility>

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

void check_spec(const RandomQpSpec& spec) {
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
}

// Uniform draws, all from one distribution object (as one function drawing everything would).
struct Uniform {
  explicit Uniform(std::mt19937_64& generator) : rng(generator) {}
  std::mt19937_64& rng;
  std::uniform_real_distribution<double> unit{0.0, 1.0};
  double operator()() { return unit(rng); }
  double between(double a, double b) { return a + (b - a) * unit(rng); }
};

// H = Q diag(lambda) Q' with eigenvalues spread geometrically over the requested condition.
Eigen::MatrixXd hessian_with_condition(int n, double condition, std::mt19937_64& rng) {
  const Eigen::MatrixXd Q = random_orthogonal(n, rng);
  Eigen::VectorXd lambda(n);
  for (int i = 0; i < n; ++i) lambda[i] = n == 1 ? 1.0 : std::pow(condition, -static_cast<double>(i) / (n - 1));
  // Assigned, not constructed from the product: Eigen evaluates the two differently in the last
  // bit, and the tests' problems are these exact ones.
  Eigen::MatrixXd H;
  H = Q * lambda.asDiagonal() * Q.transpose();
  H = 0.5 * (H + H.transpose()).eval();
  return H;
}

// Which slots (rows of C, then bounded variables) are active: 0 inactive, 1 active, 2 weakly
// active (active with a zero multiplier).
std::vector<int> choose_active_slots(const RandomQpSpec& spec, std::mt19937_64& rng) {
  const int slots = spec.inequality_rows + spec.bounded_variables;
  const int chosen = spec.active + spec.weakly_active;
  std::vector<int> order(static_cast<std::size_t>(slots));
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), rng);
  std::vector<int> role(static_cast<std::size_t>(slots), 0);
  for (int k = 0; k < chosen; ++k) role[static_cast<std::size_t>(order[static_cast<std::size_t>(k)])] = k < spec.active ? 1 : 2;
  return role;
}

struct Sides {
  double lower, upper, multiplier;
};

// The sides of one slot whose constraint value at the optimum is `value`: an inactive slot
// strictly inside by a margin, an active one on the side drawn (its multiplier's sign that of
// the side, its magnitude zero when weakly active).
Sides sides_of_slot(double value, int role, bool is_row, double two_sided_fraction, Uniform& uniform) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  const bool two_sided = !is_row || uniform() < two_sided_fraction;
  const bool at_upper = uniform() < 0.5;
  Sides s{-inf, inf, 0.0};
  if (role == 0) {
    if (two_sided || !at_upper) s.lower = value - uniform.between(0.2, 1.0);
    if (two_sided || at_upper) s.upper = value + uniform.between(0.2, 1.0);
    return s;
  }
  const double magnitude = role == 1 ? uniform.between(0.5, 2.0) : 0.0;
  if (at_upper) {
    s.upper = value;
    if (two_sided) s.lower = value - uniform.between(0.5, 2.0);
    s.multiplier = magnitude;
  } else {
    s.lower = value;
    if (two_sided) s.upper = value + uniform.between(0.5, 2.0);
    s.multiplier = -magnitude;
  }
  return s;
}

// The sides of every row of C and every bounded variable around the optimum out.x, with the
// multipliers out.y_in / out.y_x of the active ones.
void place_inequality_sides(const RandomQpSpec& spec, const std::vector<int>& role, Uniform& uniform,
                            KnownOptimumQp& out) {
  QpProblem& p = out.problem;
  const int n = spec.variables;
  const Eigen::VectorXd Cx = p.C * out.x;
  p.c_lower.resize(spec.inequality_rows);
  p.c_upper.resize(spec.inequality_rows);
  out.y_in = Eigen::VectorXd::Zero(spec.inequality_rows);
  out.y_x = Eigen::VectorXd::Zero(n);
  if (spec.bounded_variables > 0) {
    p.x_lower = Eigen::VectorXd::Constant(n, -std::numeric_limits<double>::infinity());
    p.x_upper = Eigen::VectorXd::Constant(n, std::numeric_limits<double>::infinity());
  }
  for (int slot = 0; slot < static_cast<int>(role.size()); ++slot) {
    const bool is_row = slot < spec.inequality_rows;
    const int index = is_row ? slot : n - spec.bounded_variables + (slot - spec.inequality_rows);
    const Sides s = sides_of_slot(is_row ? Cx[index] : out.x[index], role[static_cast<std::size_t>(slot)], is_row,
                                  spec.two_sided_fraction, uniform);
    (is_row ? p.c_lower : p.x_lower)[index] = s.lower;
    (is_row ? p.c_upper : p.x_upper)[index] = s.upper;
    (is_row ? out.y_in : out.y_x)[index] = s.multiplier;
  }
}

}  // namespace

KnownOptimumQp make_known_optimum_qp(const RandomQpSpec& spec, std::mt19937_64& rng) {
  check_spec(spec);
  const int n = spec.variables;
  Uniform uniform(rng);
  KnownOptimumQp out;
  QpProblem& p = out.problem;
  out.x = Eigen::VectorXd::NullaryExpr(n, [&] { return uniform.between(-1.0, 1.0); });
  p.H = hessian_with_condition(n, spec.condition, rng);
  p.A_eq = gaussian(spec.equalities, n, rng);
  p.b_eq = p.A_eq * out.x;
  out.y_eq = gaussian(spec.equalities, 1, rng).col(0);
  p.C = gaussian(spec.inequality_rows, n, rng);
  const std::vector<int> role = choose_active_slots(spec, rng);
  place_inequality_sides(spec, role, uniform, out);
  // Stationarity H x + g + A_eq' y_eq + C' y_in + y_x = 0 defines g.
  p.g = -(p.H * out.x + p.A_eq.transpose() * out.y_eq + p.C.transpose() * out.y_in + out.y_x);
  out.objective = 0.5 * out.x.dot(p.H * out.x) + p.g.dot(out.x);
  return out;
}

namespace {

// The generator spreads H's eigenvalues geometrically over random directions, unlike the
// controller's H, whose condition (median 1e9-1e11 standing: force and torque regularisation
// 1e-9 and 1e-8 against task weights near 1) comes from contact-force directions that the
// dynamics rows pin. At such a condition the generator's optimum is lost (at 1.7e11 the solver
// met it to 2e-2 only), and from about 1e5 on its unconstrained minimum lies so far from the
// optimum that a cold solve adds and drops many constraints (floating_icub at 1e6: median 9
// iterations, 90th percentile 107, for 1 active side). Up to 1e4 a cold solve takes as many
// iterations as sides are active, as the controller's do (`bench qp` at 1e4: median 1, like
// the heavy-weight trial's cold solves); tests/qp/data holds real, badly conditioned
// controller QPs for the solver's accuracy.
constexpr double kConditionCap = 1e4;

ControllerQpShape make_shape(std::string key, std::string description, std::string scenario, bool reduced,
                             int variables, int equalities, int rows, int two_sided_rows, int bounded, int active,
                             double measured_condition) {
  ControllerQpShape s{std::move(key), std::move(description), std::move(scenario), reduced, {}, measured_condition};
  s.spec.variables = variables;
  s.spec.equalities = equalities;
  s.spec.inequality_rows = rows;
  s.spec.two_sided_fraction = rows > 0 ? static_cast<double>(two_sided_rows) / rows : 0.0;
  s.spec.bounded_variables = bounded;
  s.spec.active = active;
  s.spec.condition = std::min(measured_condition, kConditionCap);
  return s;
}

}  // namespace

// Measured on the scenarios' nominal trials, every control step's QP (the controller's
// last_problem) solved once more, cold (2026-12-24; test_qp_shapes checks the dimensions). Active: sides
// with a nonzero multiplier, median over the trial [90th percentile, maximum]; condition:
// median of H's condition number (the spec's is capped at kConditionCap).
//  * heavy_weight: 1 [1, 2] active, 1.7e11 (9.5e9 on the null space of A_eq); push_reach,
//    weak_arm_reach and model_error_reach build the same shape with 1-2 [2-3, 3] active. With
//    settings.reduce_contact_chains off (Explicit, also the fallback when a leg block is near
//    singular, which no nominal trial hits): 1 [1, 2], 1.1e9.
//  * obstacle_avoidance: 0 [0, 1], 1.1e3 (obstacle_course the same).
//  * strider_balance_reach: 0 [1, 28 at two steps], 1.1e9. strider_reach: 0 [0, 1], 4.9e3
//    (strider_obstacle 0 [0, 2]).
// The dimensions are fixed by the robot and its contacts; test_qp_shapes checks them.
const std::vector<ControllerQpShape>& controller_qp_shapes() {
  static const std::vector<ControllerQpShape> shapes = {
      make_shape("floating_icub",
                 "floating-base iCub standing, both legs eliminated: 26 accelerations + 24 sole point forces, "
                 "6 floating-base dynamics rows, 32 torque + 40 friction + 12 leg joint-limit rows, 20 joint-limit "
                 "bounds",
                 "scenarios/heavy_weight.yaml", true, 50, 6, 84, 44, 20, 1, 1.7e11),
      make_shape("floating_icub_explicit",
                 "floating-base iCub standing, explicit variant: 38 accelerations + 24 forces, 6 dynamics + 12 sole "
                 "rows, 32 torque + 40 friction rows, 32 joint-limit bounds",
                 "scenarios/heavy_weight.yaml", false, 62, 18, 72, 32, 32, 1, 1.1e9),
      make_shape("fixed_icub", "fixed-base iCub: 32 accelerations, 32 torque rows, 32 joint-limit bounds",
                 "scenarios/obstacle_avoidance.yaml", true, 32, 0, 32, 32, 32, 0, 1.1e3),
      make_shape("floating_strider",
                 "floating-base Strider standing, 5-joint legs not eliminated: 29 accelerations + 36 forces, 6 "
                 "dynamics + 12 sole rows, 23 torque + 60 friction rows, 23 joint-limit bounds",
                 "scenarios/strider_balance_reach.yaml", true, 65, 18, 83, 23, 23, 0, 1.1e9),
      make_shape("fixed_strider", "fixed-base Strider: 23 accelerations, 23 torque rows, 23 joint-limit bounds",
                 "scenarios/strider_reach.yaml", true, 23, 0, 23, 23, 23, 0, 4.9e3),
  };
  return shapes;
}

const ControllerQpShape& controller_qp_shape(const std::string& key) {
  for (const ControllerQpShape& shape : controller_qp_shapes())
    if (shape.key == key) return shape;
  throw Error("unknown controller QP shape '" + key + "' (known: " +
              joined(controller_qp_shapes(), [](const ControllerQpShape& s) { return s.key; }) + ")");
}

RandomQpSpec controller_sized_spec() { return controller_qp_shapes().front().spec; }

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

namespace {

// The layout of make_controller_structured_qp: x = [qdd (dofs); tau (joints); f (wrench)].
constexpr int kDofs = 32, kJoints = 26, kWrench = 12;
constexpr int kVariables = kDofs + kJoints + kWrench;
constexpr int kQdd = 0, kTau = kDofs, kForce = kDofs + kJoints;
constexpr int kStructuredRows = 100;

// All draws of one structured problem, from one normal distribution (which keeps the second
// value of each pair it draws) and one uniform one, so that the steps below draw exactly the
// sequence one function drawing everything in the same order would.
struct StructuredDraws {
  explicit StructuredDraws(std::mt19937_64& generator) : rng(generator) {}
  std::mt19937_64& rng;
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> unit{0.0, 1.0};
  Eigen::MatrixXd gaussian(int rows, int cols) {
    Eigen::MatrixXd m(rows, cols);
    for (int j = 0; j < cols; ++j)
      for (int i = 0; i < rows; ++i) m(i, j) = normal(rng);
    return m;
  }
};

// Dynamics M qdd + h = S' tau + Jc' f with a well-conditioned random mass matrix, then the
// first foot's contact acceleration Jc1 qdd = -Jc1dot qd.
void write_structured_equalities(QpProblem& p, StructuredDraws& draw) {
  const Eigen::MatrixXd B = draw.gaussian(kDofs, kDofs);
  const Eigen::MatrixXd M = B * B.transpose() / kDofs + 0.2 * Eigen::MatrixXd::Identity(kDofs, kDofs);
  const Eigen::VectorXd h = 2.0 * draw.gaussian(kDofs, 1).col(0);
  const Eigen::MatrixXd Jc = 0.3 * draw.gaussian(kWrench, kDofs);
  p.A_eq = Eigen::MatrixXd::Zero(kDofs + 6, kVariables);
  p.b_eq = Eigen::VectorXd::Zero(kDofs + 6);
  p.A_eq.block(0, kQdd, kDofs, kDofs) = M;
  p.A_eq.block(kDofs - kJoints, kTau, kJoints, kJoints) = -Eigen::MatrixXd::Identity(kJoints, kJoints);
  p.A_eq.block(0, kForce, kDofs, kWrench) = -Jc.transpose();
  p.b_eq.head(kDofs) = -h;
  p.A_eq.block(kDofs, kQdd, 6, kDofs) = Jc.topRows(6);
  p.b_eq.tail(6) = 0.1 * draw.gaussian(6, 1).col(0);
}

// Per foot fz >= 0, a friction pyramid |fx|, |fy| <= mu fz and a centre of pressure box
// |tx|, |ty| <= d fz (wrench order fx fy fz tx ty tz), from row 0; returns the next row.
int write_structured_contact_rows(QpProblem& p) {
  const double mu = 0.5, d = 0.04;
  int row = 0;
  for (int foot = 0; foot < 2; ++foot) {
    const int w = kForce + 6 * foot;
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
  return row;
}

// From `row` on: joint acceleration limits, then random two-sided "Cartesian acceleration"
// limits up to the last row.
void write_structured_acceleration_rows(QpProblem& p, int row, StructuredDraws& draw) {
  for (int j = 0; j < kJoints; ++j, ++row) {
    p.C(row, kQdd + kDofs - kJoints + j) = 1.0;
    p.c_lower[row] = -20.0;
    p.c_upper[row] = 20.0;
  }
  while (row < kStructuredRows) {
    p.C.row(row).segment(kQdd, kDofs) = 0.3 * draw.gaussian(1, kDofs);
    const double limit = 3.0 + 5.0 * draw.unit(draw.rng);
    p.c_lower[row] = -limit;
    p.c_upper[row++] = limit;
  }
}

// A 6-D hand task (weight 1), full posture (weight 1e-4), regularisation.
void write_structured_objective(QpProblem& p, double task_acceleration, StructuredDraws& draw) {
  const Eigen::MatrixXd J_hand = 0.5 * draw.gaussian(6, kDofs);
  const Eigen::VectorXd a_hand = task_acceleration * draw.gaussian(6, 1).col(0);
  const Eigen::VectorXd a_posture = 2.0 * draw.gaussian(kJoints, 1).col(0);
  Eigen::MatrixXd J_posture = Eigen::MatrixXd::Zero(kJoints, kDofs);
  J_posture.rightCols(kJoints).setIdentity();
  p.H = Eigen::MatrixXd::Zero(kVariables, kVariables);
  p.g = Eigen::VectorXd::Zero(kVariables);
  p.H.block(kQdd, kQdd, kDofs, kDofs) = J_hand.transpose() * J_hand + 1e-4 * J_posture.transpose() * J_posture;
  p.g.segment(kQdd, kDofs) = -(J_hand.transpose() * a_hand + 1e-4 * J_posture.transpose() * a_posture);
  p.H.diagonal().segment(kQdd, kDofs).array() += 1e-7;
  p.H.diagonal().segment(kTau, kJoints).array() += 1e-8;
  p.H.diagonal().segment(kForce, kWrench).array() += 1e-9;
  p.H = 0.5 * (p.H + p.H.transpose()).eval();
}

}  // namespace

std::string structured_qp_description() {
  return std::to_string(kVariables) + " variables (" + std::to_string(kDofs) + " accelerations, " +
         std::to_string(kJoints) + " torques, two 6-D wrenches), " + std::to_string(kDofs + 6) + " equalities, " +
         std::to_string(kStructuredRows) + " rows, " + std::to_string(kJoints) +
         " bounded variables: torques as variables, a formulation the controller no longer builds";
}

QpProblem make_controller_structured_qp(std::mt19937_64& rng, double task_acceleration) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  StructuredDraws draw(rng);
  QpProblem p;
  write_structured_equalities(p, draw);
  p.C = Eigen::MatrixXd::Zero(kStructuredRows, kVariables);
  p.c_lower = Eigen::VectorXd::Constant(kStructuredRows, -inf);
  p.c_upper = Eigen::VectorXd::Constant(kStructuredRows, inf);
  write_structured_acceleration_rows(p, write_structured_contact_rows(p), draw);
  p.x_lower = Eigen::VectorXd::Constant(kVariables, -inf);
  p.x_upper = Eigen::VectorXd::Constant(kVariables, inf);
  p.x_lower.segment(kTau, kJoints).setConstant(-24.0);
  p.x_upper.segment(kTau, kJoints).setConstant(24.0);
  write_structured_objective(p, task_acceleration, draw);
  return p;
}

}  // namespace wbtune::qp
