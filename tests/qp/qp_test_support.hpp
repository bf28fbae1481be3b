#pragma once
// Independent checks of a QP answer: KKT residuals computed from the problem data alone, and
// a reference solution from ALGLIB's dense IPM.
#include "wbtune/qp/qp_problem.hpp"
#include "wbtune/qp/random_qp.hpp"

#include <optional>
#include <random>

namespace wbtune::qp::test {

// Largest relative violation of each KKT condition (0 is exact).
struct KktResiduals {
  double stationarity = 0.0;     // |H x + g + A_eq' y_eq + C' y_in + y_x| / size of its terms
  double primal = 0.0;           // equality and inequality violations / row scale
  double dual = 0.0;             // wrong-sign multipliers (or multipliers of infinite bounds)
  double complementarity = 0.0;  // |y_i| * gap to the bound its sign selects
  double worst() const;
};

KktResiduals kkt_residuals(const QpProblem& problem, const QpResult& result);

// ALGLIB minqp (dense IPM) solution, or nullopt if ALGLIB reports failure.
std::optional<Eigen::VectorXd> alglib_solution(const QpProblem& problem);

double objective(const QpProblem& problem, const Eigen::VectorXd& x);

// A demanding problem for the solver's own tests: 70 variables, 38 equalities, 100 rows (half
// two-sided), 26 bounded variables, 30 sides active, condition 1e6. The size of an older
// controller formulation (torques as variables) and about ten times the active set of any QP
// the controller builds today (controller_qp_shapes() in wbtune/qp/random_qp.hpp has those),
// so that a cold solve takes some 30 iterations and a drifting sequence changes active sets.
RandomQpSpec many_active_spec();

// |a - b|_inf / (1 + |b|_inf)
double relative_difference(const Eigen::VectorXd& a, const Eigen::VectorXd& b);

}  // namespace wbtune::qp::test
