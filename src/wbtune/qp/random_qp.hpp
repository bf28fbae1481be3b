#pragma once
// Random QPs with a known optimum, for tests and benchmarks. The optimum x*, the active set
// and the multipliers are chosen first and the data is built around them (g from
// stationarity, active bounds through x*), so the answer is known exactly and the number of
// active constraints is set by the caller.
#include "wbtune/qp/qp_problem.hpp"

#include <random>
#include <string>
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

// A QP shape the whole-body controller builds (control/whole_body_formulation.hpp) as a
// RandomQpSpec: variables, equalities, rows of C, the fraction of them with two sides and the
// bounded variables are what the controller builds for `scenario`; `active` is the median
// over its nominal trial (controller_qp_shapes() in the .cpp has the spread). The condition of
// H is the measured one capped at 1e4 (the .cpp says why). test_qp_shapes
// (tests/qp/test_controller_shapes.cpp) builds each scenario's QP and checks the dimensions.
struct ControllerQpShape {
  std::string key;          // for `bench qp --shape`, e.g. "floating_icub"
  std::string description;  // what the controller's QP consists of, in words
  std::string scenario;     // the shipped scenario it is measured on, relative to the source tree
  bool reduced = true;      // the controller's default Reduced variant (else Explicit)
  RandomQpSpec spec;
  double measured_condition = 0.0;  // median condition number of the controller's H
};

// The shapes the controller builds for the shipped robots today, the default first:
// floating_icub, the paper's heavy-weight scenario (and the push, weak-arm and model-error ones).
const std::vector<ControllerQpShape>& controller_qp_shapes();
// The shape of that key; throws Error listing the keys for an unknown one.
const ControllerQpShape& controller_qp_shape(const std::string& key);

// controller_qp_shapes().front().spec: the floating-base iCub standing on both soles with both
// legs eliminated (scenarios/heavy_weight.yaml).
RandomQpSpec controller_sized_spec();

// Not built around a known optimum: a QP with the structure of an older, larger formulation of
// the whole-body controller, with torques as variables, that the controller no longer builds
// (it eliminates the torques and, standing, the legs: controller_qp_shapes()). Variables
// [joint accelerations (32), torques (26), two 6-D contact wrenches (12)] = 70; 38 equalities
// from random "dynamics" M qdd - S' tau - Jc' f = -h and one foot's contact acceleration; 100
// rows of friction pyramid, centre-of-pressure and acceleration limits; torque bounds; task +
// regularisation weights like the controller's (1e-7, 1e-8, 1e-9), so that H spans about ten
// decades. Kept as a badly scaled test problem (tests/qp/data records two of them).
QpProblem make_controller_structured_qp(std::mt19937_64& rng, double task_acceleration = 30.0);
// make_controller_structured_qp's shape in one line, for reports.
std::string structured_qp_description();

// A sequence of problems drifting smoothly from `base`: every entry of g and b_eq follows a
// sinusoid with its own random phase, of amplitude g_amplitude * |g|_inf (b_amplitude *
// max(1, |b_eq|_inf)); each step advances the phases by `phase_step` radians.
std::vector<QpProblem> make_slowly_varying_sequence(const QpProblem& base, int steps, double g_amplitude,
                                                    double b_amplitude, double phase_step, std::mt19937_64& rng);

}  // namespace wbtune::qp
