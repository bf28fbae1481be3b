#include "wbtune/bo/hyperparameter_policy.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/common/text.hpp"

#include <nlopt.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

namespace wbtune::bo {

namespace {
const EnumNames<HyperparameterPolicy>& hyperparameter_policy_names() {
  static const EnumNames<HyperparameterPolicy> names{{HyperparameterPolicy::fixed, "fixed"},
                                                     {HyperparameterPolicy::data_driven_length_scales, "data_driven_length_scales"},
                                                     {HyperparameterPolicy::maximum_likelihood, "maximum_likelihood"}};
  return names;
}
}  // namespace

std::string to_string(HyperparameterPolicy value) { return hyperparameter_policy_names().name(value); }

HyperparameterPolicy hyperparameter_policy_from_string(const std::string& name) {
  return hyperparameter_policy_names().parse(name, "bo: hyperparameter policy");
}

namespace {
void require_positive_range(double low, double high, const char* field) {
  if (!std::isfinite(low) || !std::isfinite(high) || !(low > 0.0) || !(low <= high)) {
    std::ostringstream msg;
    msg << "bo: likelihood fit " << field << " bounds are [" << low << ", " << high
        << "]; expected finite 0 < min <= max";
    throw Error(msg.str());
  }
}
}  // namespace

void check_settings(const DataDrivenLengthScaleSettings& settings) {
  if (!std::isfinite(settings.factor) || !(settings.factor > 0.0)) {
    std::ostringstream msg;
    msg << "bo: data-driven length-scale factor is " << settings.factor << "; expected a finite value > 0";
    throw Error(msg.str());
  }
  if (!std::isfinite(settings.degenerate_length_scale) || !(settings.degenerate_length_scale > 0.0)) {
    std::ostringstream msg;
    msg << "bo: data-driven degenerate length scale is " << settings.degenerate_length_scale
        << "; expected a finite value > 0";
    throw Error(msg.str());
  }
  if (!std::isfinite(settings.min_length_scale) || !(settings.min_length_scale > 0.0)) {
    std::ostringstream msg;
    msg << "bo: data-driven minimum length scale is " << settings.min_length_scale << "; expected a finite value > 0";
    throw Error(msg.str());
  }
}

void check_settings(const LikelihoodFitSettings& settings) {
  if (settings.starts < 1) throw Error("bo: likelihood fit needs at least 1 start");
  if (settings.max_evaluations < 1) throw Error("bo: likelihood fit needs max_evaluations >= 1");
  if (settings.refit_every < 1) throw Error("bo: likelihood fit refit_every must be >= 1");
  require_positive_range(settings.min_length_scale, settings.max_length_scale, "length-scale");
  require_positive_range(settings.min_signal_variance, settings.max_signal_variance, "signal-variance");
  require_positive_range(settings.min_noise_variance, settings.max_noise_variance, "noise-variance");
  if (!std::isfinite(settings.length_scale_prior_median) || !(settings.length_scale_prior_median > 0.0)) {
    std::ostringstream msg;
    msg << "bo: likelihood fit length_scale_prior_median is " << settings.length_scale_prior_median
        << "; expected a finite value > 0";
    throw Error(msg.str());
  }
  if (!std::isfinite(settings.max_noise_to_signal) || settings.max_noise_to_signal < 0.0) {
    std::ostringstream msg;
    msg << "bo: likelihood fit max_noise_to_signal is " << settings.max_noise_to_signal
        << "; expected a finite value >= 0 (0 = no limit)";
    throw Error(msg.str());
  }
  if (!std::isfinite(settings.length_scale_prior_sigma) || settings.length_scale_prior_sigma < 0.0) {
    std::ostringstream msg;
    msg << "bo: likelihood fit length_scale_prior_sigma is " << settings.length_scale_prior_sigma
        << "; expected a finite value >= 0 (0 = no prior)";
    throw Error(msg.str());
  }
}

Eigen::VectorXd data_driven_length_scales(const Eigen::MatrixXd& unit_inputs, const DataDrivenLengthScaleSettings& settings) {
  check_settings(settings);
  const Eigen::Index n = unit_inputs.rows();
  Eigen::VectorXd scales = Eigen::VectorXd::Constant(unit_inputs.cols(), settings.degenerate_length_scale);
  if (n < 2) return scales;
  for (Eigen::Index d = 0; d < unit_inputs.cols(); ++d) {
    const double mean = unit_inputs.col(d).mean();
    const double variance = (unit_inputs.col(d).array() - mean).square().sum() / static_cast<double>(n - 1);
    if (variance > 0.0) scales[d] = std::max(settings.factor * variance, settings.min_length_scale);
  }
  return scales;
}

namespace {

struct FitProblem {
  LikelihoodModel model;
  double prior_log_median = 0.0;
  double prior_sigma = 0.0;  // 0: no prior
  const Eigen::MatrixXd* inputs;
  const Eigen::VectorXd* residual;
  Eigen::VectorXd full;            // all parameters; the free ones are overwritten
  std::vector<int> free_index;     // positions of the optimised parameters in `full`
  double best_objective = -std::numeric_limits<double>::infinity();
  double best_value = 0.0;  // log likelihood at `best`
  Eigen::VectorXd best;
  // The same among points whose noise is at most max_noise_to_signal x the signal variance.
  double max_log_noise_to_signal = std::numeric_limits<double>::infinity();
  double best_kept_objective = -std::numeric_limits<double>::infinity();
  double best_kept_value = 0.0;
  Eigen::VectorXd best_kept;
};

// Step of negative_log_likelihood: remembers the best point overall and the best one outside
// the noise-dominated mode.
void remember(FitProblem& problem, double objective, double value) {
  if (objective > problem.best_objective) {
    problem.best_objective = objective;
    problem.best_value = value;
    problem.best = problem.full;
  }
  const auto m = problem.model.length_scale_count;
  const bool kept = problem.full[m + 1] - problem.full[m] <= problem.max_log_noise_to_signal;
  if (kept && objective > problem.best_kept_objective) {
    problem.best_kept_objective = objective;
    problem.best_kept_value = value;
    problem.best_kept = problem.full;
  }
}

double negative_log_likelihood(unsigned count, const double* x, double* grad, void* data) {
  auto& problem = *static_cast<FitProblem*>(data);
  for (unsigned i = 0; i < count; ++i) problem.full[problem.free_index[i]] = x[i];
  Eigen::VectorXd gradient;
  const double value = log_marginal_likelihood(problem.model, *problem.inputs, *problem.residual, problem.full,
                                               grad ? &gradient : nullptr);
  if (!std::isfinite(value)) {
    if (grad) std::fill(grad, grad + count, 0.0);
    return 1e300;  // infeasible region: tell the optimiser it is very bad
  }
  double objective = value;
  if (problem.prior_sigma > 0.0) {
    const double inverse_variance = 1.0 / (problem.prior_sigma * problem.prior_sigma);
    for (int i = 0; i < problem.model.length_scale_count; ++i) {
      const double offset = problem.full[i] - problem.prior_log_median;
      objective -= 0.5 * offset * offset * inverse_variance;
      if (grad) gradient[i] -= offset * inverse_variance;
    }
  }
  remember(problem, objective, value);
  if (grad)
    for (unsigned i = 0; i < count; ++i) grad[i] = -gradient[problem.free_index[i]];
  return -objective;
}

// fit_maximum_likelihood's steps.

// The problem at the start: the current log hyperparameters in `full`, the prior, the noise rule.
FitProblem start_problem(const Kernel& start_kernel, double start_noise_variance, const Eigen::MatrixXd& unit_inputs,
                         const Eigen::VectorXd& residual, double base_jitter, const LikelihoodFitSettings& settings,
                         bool profile_mean) {
  const int m = static_cast<int>(start_kernel.length_scales().size());
  FitProblem problem;
  problem.model = {start_kernel.type(), m, base_jitter, profile_mean};
  problem.prior_log_median = std::log(settings.length_scale_prior_median);
  problem.prior_sigma = settings.length_scale_prior_sigma;
  problem.inputs = &unit_inputs;
  problem.residual = &residual;
  if (settings.max_noise_to_signal > 0.0) problem.max_log_noise_to_signal = std::log(settings.max_noise_to_signal);
  problem.full.resize(m + 2);
  problem.full.head(m + 1) = start_kernel.log_parameters();
  problem.full[m + 1] = std::log(std::max(start_noise_variance, 1e-300));
  return problem;
}

struct LogBounds {
  std::vector<double> lower, upper;  // per free parameter
};

// Marks the free parameters (length scales, signal variance, the noise if learned) in
// problem.free_index and returns their log bounds.
LogBounds free_parameters(FitProblem& problem, const LikelihoodFitSettings& settings) {
  const int m = problem.model.length_scale_count;
  LogBounds bounds;
  for (int i = 0; i < m; ++i) {
    problem.free_index.push_back(i);
    bounds.lower.push_back(std::log(settings.min_length_scale));
    bounds.upper.push_back(std::log(settings.max_length_scale));
  }
  problem.free_index.push_back(m);
  bounds.lower.push_back(std::log(settings.min_signal_variance));
  bounds.upper.push_back(std::log(settings.max_signal_variance));
  if (settings.learn_noise) {
    problem.free_index.push_back(m + 1);
    bounds.lower.push_back(std::log(settings.min_noise_variance));
    bounds.upper.push_back(std::log(settings.max_noise_variance));
  }
  return bounds;
}

// One L-BFGS run; the best points it meets are remembered in `problem`.
void run_start(FitProblem& problem, const LogBounds& bounds, const LikelihoodFitSettings& settings, Random& random,
               int start) {
  const auto count = static_cast<unsigned>(problem.free_index.size());
  std::vector<double> x(count);
  for (unsigned i = 0; i < count; ++i) {
    // Start 0 warm-starts from the current hyperparameters (moved into the box if needed).
    x[i] = start == 0 ? std::clamp(problem.full[problem.free_index[i]], bounds.lower[i], bounds.upper[i])
                      : random.uniform(bounds.lower[i], bounds.upper[i]);
  }
  if (start == 0)  // `full` must hold the fixed entries only; reset free ones from x
    for (unsigned i = 0; i < count; ++i) problem.full[problem.free_index[i]] = x[i];
  nlopt::opt optimizer(nlopt::LD_LBFGS, count);
  optimizer.set_lower_bounds(bounds.lower);
  optimizer.set_upper_bounds(bounds.upper);
  optimizer.set_min_objective(negative_log_likelihood, &problem);
  optimizer.set_maxeval(settings.max_evaluations);
  optimizer.set_ftol_rel(1e-10);
  optimizer.set_xtol_rel(1e-7);
  double value = 0.0;
  try {
    optimizer.optimize(x, value);
  } catch (const std::exception&) {
    // Round-off or line-search failures still leave the best point seen in `problem.best`.
  }
}

}  // namespace

FittedHyperparameters fit_maximum_likelihood(const Kernel& start_kernel, double start_noise_variance,
                                             const Eigen::MatrixXd& unit_inputs, const Eigen::VectorXd& residual,
                                             double base_jitter, const LikelihoodFitSettings& settings, Random& random,
                                             bool profile_mean) {
  check_settings(settings);
  const int m = static_cast<int>(start_kernel.length_scales().size());
  FitProblem problem =
      start_problem(start_kernel, start_noise_variance, unit_inputs, residual, base_jitter, settings, profile_mean);
  const LogBounds bounds = free_parameters(problem, settings);
  for (int start = 0; start < settings.starts; ++start) run_start(problem, bounds, settings, random, start);
  if (problem.best.size() == 0) throw Error("bo: maximum-likelihood fit found no hyperparameters with a finite likelihood");
  // A noise-dominated fit is used only when every point tried was one.
  const bool use_kept = problem.best_kept.size() != 0;
  const Eigen::VectorXd& best = use_kept ? problem.best_kept : problem.best;
  return {start_kernel.with_log_parameters(best.head(m + 1)), std::exp(best[m + 1]),
          use_kept ? problem.best_kept_value : problem.best_value};
}

}  // namespace wbtune::bo
