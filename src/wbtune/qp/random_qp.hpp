#pragma once
// Random QPs with a known optimum, for tests and benchmarks. The optimum x*, the active set
// and the multipliers are chosen first and the data is built around them (g from
// stationarity, active bounds through x*), so the answer is known exactly and the number of
// active constraints is set by the caller.
#include "wbtune/qp/qp_problem.hpp"

#include <random>
#include <vector>

namespace wbtune::qp {

struct RandomQpSpec {
  int variables = 20;
  int equalities = 5;
  int inequality_rows = 20;      // rows of C
  int bounded_variables = 0;     // the last ones get lower and upper bounds
  int active = 8;                // inequality sides (rows of C or bounds) active with multiplier != 0
  int weakly_active = 0;         // active at the optimum with zero multiplier (degenerate)
  double two_sided_fraction = 0.5;  // rows of C with both a lower and an upper side
  double condition = 1e3;        // condition number of H
};

struct KnownOptimumQp {
  QpProblem problem;
  Eigen::VectorXd x;  // the optimum
  Eigen::VectorXd y_eq, y_in, y_x;  // its multipliers (contract's sign convention)
  double objective = 0.0;
};

// Requires equalities + active + weakly_active <= variables (so the active normals are
// linearly independent with probability one) and active + weakly_active <= rows + bounds.
KnownOptimumQp make_known_optimum_qp(const RandomQpSpec& spec, std::mt19937_64& rng);

// The controller's problem size: 70 variables, 38 equalities, 100 rows of C, bounds on 26
// "torques", about 30 active constraints, H conditioned like a weighted task QP.
RandomQpSpec controller_sized_spec();

// Not built around a known optimum: a QP with the structure of the structure of the whole-body controller's: variables
// [joint accelerations (32), torques (26), two 6-D contact wrenches (12)], equalities from
// random "dynamics" M qdd - S' tau - Jc' f = -h and one foot's contact acceleration, friction
// pyramid and centre-of-pressure rows, acceleration limit rows, torque bounds, and task +
// regularisation weights like the controller's (1e-7, 1e-8, 1e-9).
QpProblem make_controller_structured_qp(std::mt19937_64& rng, double task_acceleration = 30.0);

// A sequence of problems drifting smoothly from `base`: every entry of g and b_eq follows a
// sinusoid with its own random phase, of amplitude g_amplitude * |g|_inf (b_amplitude *
// max(1, |b_eq|_inf)); each step advances the phases by `phase_step` radians.
std::vector<QpProblem> make_slowly_varying_sequence(const QpProblem& base, int steps, double g_amplitude,
                                                    double b_amplitude, double phase_step, std::mt19937_64& rng);

}  // namespace wbtune::qp
