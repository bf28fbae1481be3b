#pragma once
// How the GP's kernel and noise are chosen before each suggestion:
//  fixed                      - as configured, never changed;
//  data_driven_length_scales  - the authors' rule: per dimension, factor x sample variance of
//                               the sampled unit-cube inputs, floored so that a dimension whose
//                               samples share one value (or a single sample) stays usable;
//  maximum_likelihood         - maximise the log marginal likelihood over log length scales,
//                               log signal variance and (optionally) log noise, within bounds,
//                               multi-start L-BFGS with analytic gradients (NLopt); with a
//                               length-scale prior set, the log posterior (MAP) instead.
#include "wbtune/bo/kernel.hpp"
#include "wbtune/bo/marginal_likelihood.hpp"
#include "wbtune/bo/random.hpp"

#include <Eigen/Core>

#include <string>

namespace wbtune::bo {

enum class HyperparameterPolicy { fixed, data_driven_length_scales, maximum_likelihood };

std::string to_string(HyperparameterPolicy policy);
HyperparameterPolicy hyperparameter_policy_from_string(const std::string& name);

struct DataDrivenLengthScaleSettings {
  double factor = 1.0;  // per scenario in the original
  // Used for a dimension whose samples share one value (zero variance, e.g. a single sample),
  // where the original rule gives 0. Half the unit range keeps the posterior mean far from the
  // sample representable, so the LCB argmin is still the farthest grid point.
  double degenerate_length_scale = 0.5;
  double min_length_scale = 0.05;  // floor for tiny but non-zero variances (unit-cube units)
};

// Unbiased sample variance (n - 1) per column times factor, at least min_length_scale; a
// dimension with zero variance (or fewer than two samples) gets degenerate_length_scale.
Eigen::VectorXd data_driven_length_scales(const Eigen::MatrixXd& unit_inputs, const DataDrivenLengthScaleSettings& settings);

struct LikelihoodFitSettings {
  int starts = 4;              // the current hyperparameters plus random points in the box
  int max_evaluations = 150;   // per start
  double min_length_scale = 0.01;
  double max_length_scale = 20.0;
  double min_signal_variance = 0.01;  // in the GP's (possibly standardised) output units
  double max_signal_variance = 100.0;
  bool learn_noise = true;
  double min_noise_variance = 1e-8;
  double max_noise_variance = 1.0;
  int refit_every = 1;  // samples between fits
  // Log-normal prior on each length scale (maximum a posteriori instead of maximum
  // likelihood): log l ~ N(log median, sigma^2). sigma = 0 means no prior.
  double length_scale_prior_median = 0.5;
  double length_scale_prior_sigma = 0.0;
  // Rejects the "everything is noise" mode: a fit whose noise variance exceeds this times
  // its signal variance is used only when no start found any other (0 = no rule). With
  // standardised outputs (variance 1) a noise-dominated fit explains the data by a flat mean,
  // and EI then keeps proposing the same point.
  double max_noise_to_signal = 0.0;
};

struct FittedHyperparameters {
  Kernel kernel;
  double noise_variance;
  double log_likelihood;  // log marginal likelihood of the result (without the prior)
};

// Throws wbtune::Error for inconsistent bounds. `residual` = targets minus the prior mean;
// with profile_mean a constant mean is fitted on top of it (see marginal_likelihood.hpp;
// the GP then takes that mean from GaussianProcess::generalized_least_squares_mean()).
FittedHyperparameters fit_maximum_likelihood(const Kernel& start_kernel, double start_noise_variance,
                                             const Eigen::MatrixXd& unit_inputs, const Eigen::VectorXd& residual,
                                             double base_jitter, const LikelihoodFitSettings& settings, Random& random,
                                             bool profile_mean = false);

void check_settings(const DataDrivenLengthScaleSettings& settings);
void check_settings(const LikelihoodFitSettings& settings);

}  // namespace wbtune::bo
