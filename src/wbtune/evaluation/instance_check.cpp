#include "wbtune/evaluation/instance_check.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/common/text.hpp"
#include "wbtune/scenario/trial_runner.hpp"

#include <chrono>
#include <cmath>
#include <vector>

namespace wbtune::evaluation {

namespace {

// Grid point `flat` (lexicographic, the last variable fastest) of levels^n points over the box.
Eigen::VectorXd grid_point(long flat, int levels, const Eigen::VectorXd& lower, const Eigen::VectorXd& upper) {
  Eigen::VectorXd x(lower.size());
  for (Eigen::Index i = lower.size() - 1; i >= 0; --i) {
    const long level = flat % levels;
    flat /= levels;
    x(i) = lower(i) + (upper(i) - lower(i)) * static_cast<double>(level) / (levels - 1);
  }
  return x;
}

}  // namespace

int check_levels(Family family) { return family_check_levels(family); }

namespace {

// Test 2 for an instance with witnesses: the first of them that succeeds.
void check_witnesses(const ProblemInstance& instance, const scenario::TrialRunner& runner, InstanceCheck& check) {
  const int count = static_cast<int>(instance.witnesses.size());
  check.grid_points = count;
  for (const Eigen::VectorXd& omega : instance.witnesses) {
    ++check.trials;
    if (runner.run(omega).success) {
      check.success_omega = omega;
      break;
    }
  }
  check.valid = check.success_omega.has_value();
  check.reason = check.valid ? "valid: the nominal trial fails and the family's witness " +
                                   std::to_string(check.trials - 1) + " of " + std::to_string(count) + " succeeds"
                             : "dropped: none of the family's " + std::to_string(count) + " witness omegas succeeds";
}

}  // namespace

InstanceCheck check_instance(const ProblemInstance& instance, int levels) {
  if (levels < 2 && instance.witnesses.empty())
    throw Error("instance check: grid levels must be >= 2, got " + std::to_string(levels));
  const auto start = std::chrono::steady_clock::now();
  const scenario::TrialRunner runner(instance.scenario);
  InstanceCheck check;
  check.instance = instance.index;
  const Eigen::VectorXd nominal = runner.default_omega();
  const scenario::TrialOutcome outcome = runner.run(nominal);
  check.trials = 1;
  check.nominal_success = outcome.success;
  check.nominal_goal_error = outcome.goal_error;
  check.nominal_failure = outcome.failure;
  const Eigen::VectorXd& lower = runner.bounds().lower;
  const Eigen::VectorXd& upper = runner.bounds().upper;
  const long points = instance.witnesses.empty() ? std::lround(std::pow(levels, static_cast<double>(lower.size()))) : 0;
  check.grid_points = static_cast<int>(points);
  const std::string grid = std::to_string(levels) + "^" + std::to_string(lower.size()) + " grid";
  if (outcome.success) {
    check.reason = "dropped: the nominal trial succeeds (goal error " + number_text(outcome.goal_error) + " m)";
  } else if (!instance.witnesses.empty()) {
    check_witnesses(instance, runner, check);
  } else {
    for (long k = 0; k < points && !check.success_omega; ++k) {
      const Eigen::VectorXd omega = grid_point(k, levels, lower, upper);
      if ((omega - nominal).cwiseAbs().maxCoeff() < 1e-12) continue;  // known to fail
      ++check.trials;
      if (runner.run(omega).success) check.success_omega = omega;
    }
    check.valid = check.success_omega.has_value();
    check.reason = check.valid ? "valid: the nominal trial fails and a point of the " + grid + " succeeds (found after " +
                                     std::to_string(check.trials - 1) + " grid rollouts)"
                               : "dropped: no point of the " + grid + " over the bounds succeeds";
  }
  check.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return check;
}

}  // namespace wbtune::evaluation
