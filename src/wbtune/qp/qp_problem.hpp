#pragma once
// A dense convex QP as the controller hands it to a solver: the solver sees only matrices.
//
//   minimise    1/2 x' H x + g' x
//   subject to  A_eq x = b_eq
//               c_lower <= C x <= c_upper      (either side may be -inf/+inf)
//               x_lower <= x <= x_upper        (either side may be -inf/+inf)
#include <Eigen/Core>

#include <string>

namespace wbtune::qp {

struct QpProblem {
  Eigen::MatrixXd H;  // n x n, symmetric positive definite
  Eigen::VectorXd g;  // n
  Eigen::MatrixXd A_eq;  // m_eq x n
  Eigen::VectorXd b_eq;
  Eigen::MatrixXd C;  // m_in x n
  Eigen::VectorXd c_lower, c_upper;
  Eigen::VectorXd x_lower, x_upper;  // empty means unbounded

  int variables() const { return static_cast<int>(H.rows()); }
};

enum class QpStatus {
  Optimal,
  Infeasible,         // no x satisfies the constraints
  MaxIterations,      // gave up; x is the last iterate and may violate constraints
  NotConvex,          // H is not (numerically) positive definite
  InvalidInput,       // sizes mismatch, NaN or inf in data, lower > upper
};

std::string to_string(QpStatus status);

struct QpResult {
  QpStatus status = QpStatus::InvalidInput;
  Eigen::VectorXd x;
  double objective = 0.0;
  int iterations = 0;
  // The warm start's active set was the optimum and was solved in one factorisation
  // (ActiveSetKkt), without the dual iteration; iterations is then 0.
  bool direct_warm_start = false;
  // Lagrange multipliers, with stationarity  H x + g + A_eq' y_eq + C' y_in + y_x = 0:
  // y_in[i] >= 0 where the upper bound of row i is active, <= 0 where the lower one is, 0 if
  // inactive (y_x likewise for the variable bounds).
  Eigen::VectorXd y_eq, y_in, y_x;
  std::string message;  // what went wrong, for non-Optimal statuses
};

}  // namespace wbtune::qp
