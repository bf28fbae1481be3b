#pragma once
// Every choice the optimiser makes, in one struct, with two presets:
//  paper_settings()   - Algorithm 1 of Lober et al. 2016 as published: zero mean, squared
//                       exponential kernel, prior variance 1, no noise, length scales by the
//                       authors' data-driven rule, 20-step grid per dimension, LCB with the
//                       variance and the paper's kappa, one initial sample (the caller's
//                       default point), stop at C >= 99 % or 30 iterations, result = the LCB
//                       argmin grid point. Costs are normalised by the first cost by the caller.
//  default_settings() - our best general setting: ARD Matern 5/2, a learned constant mean,
//                       standardised and Yeo-Johnson-warped outputs, length scales by
//                       maximum a posteriori (log-normal prior) with signal variance and noise
//                       by maximum likelihood, refitted every sample, EI optimised
//                       continuously (no grid), Sobol initial points plus the caller's default
//                       point, an iteration budget, and a stop once EI's optimum repeats a
//                       trial already run (measurements: settings.cpp).
//                       Failed trials enter the GP at the worst successful cost; the noise
//                       is kept below the signal and the observed spread, and a
//                       suggestion never repeats an observed point (no collapse into noise),
//                       nor lands within half the caller's resolution of one on every axis.
//                       On robots that can fall, a GP classifier of the failed trials keeps
//                       every trial where it predicts a failure probability of at most 0.2.
// Presets and enum names: settings.cpp; check_settings: settings_check.cpp. The JSON form (a
// partial object on top of a preset, unknown keys rejected): record/bo_settings_json.hpp.
#include "wbtune/bo/acquisition.hpp"
#include "wbtune/bo/acquisition_search.hpp"
#include "wbtune/bo/failure_imputation.hpp"
#include "wbtune/bo/hyperparameter_policy.hpp"
#include "wbtune/bo/initial_design.hpp"
#include "wbtune/bo/kernel.hpp"
#include "wbtune/bo/output_transform.hpp"
#include "wbtune/bo/safe_search.hpp"
#include "wbtune/bo/stopping_criteria.hpp"
#include "wbtune/bo/trust_region.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace wbtune::bo {

// data_mean centres the outputs on their average; learned fits a constant mean with the
// hyperparameters (its maximum-likelihood value for the current kernel, kept up to date as
// samples arrive), which down-weights clustered samples, e.g. many in one basin.
enum class MeanType { zero, constant, data_mean, learned };
enum class AcquisitionSearch { grid, continuous };
enum class RecommendationType {
  best_observed,              // the sample with the lowest observed value
  posterior_mean_at_samples,  // the sample whose posterior mean is lowest (robust to noise)
  acquisition_argmin,         // the last BO suggestion (the paper's result)
};

// What a batch proposal (batch_proposal.hpp) pretends the costs of its points still running
// are, so that the next point of the batch goes elsewhere (Ginsbourger, Le Riche & Carraro,
// "Kriging is well-suited to parallelize optimization", 2010).
enum class BatchLie {
  kriging_believer,   // the posterior mean at the point
  constant_liar_min,  // the lowest cost observed so far (optimistic: the batch spreads less)
  constant_liar_max,  // the highest cost observed so far (pessimistic: the batch spreads more)
};

struct Settings {
  std::string preset = "default";  // informative only: which preset these started from

  KernelType kernel = KernelType::matern52;
  bool ard = true;  // one length scale per dimension (else one shared)
  MeanType mean = MeanType::learned;
  double mean_value = 0.0;          // for MeanType::constant, in the caller's output units
  bool standardize_outputs = true;  // divide outputs by their sample standard deviation
  OutputWarping output_warping = OutputWarping::yeo_johnson;  // needs standardised, centred outputs
  double length_scale = 0.3;        // fixed or starting value (unit-cube units)
  double signal_variance = 1.0;     // fixed or starting value (GP output units)
  double noise_variance = 1e-6;     // fixed or starting value (GP output units)
  // Diagonal safety term, relative to the signal variance. Together with the learned
  // noise's floor it bounds how finely the GP resolves a minimum: the posterior sd at a
  // sample is about sqrt(noise + jitter) output spreads (settings.cpp, "diagonal floor").
  double jitter = 1e-12;

  // How failed trials (flagged by the caller) enter the GP (failure_imputation.hpp).
  FailureImputation failures = FailureImputation::worst_success;
  // A classifier of those failures keeps the trials where it predicts few (safe_search.hpp).
  SafetySettings safety;

  HyperparameterPolicy hyperparameters = HyperparameterPolicy::maximum_likelihood;
  DataDrivenLengthScaleSettings data_driven;
  LikelihoodFitSettings likelihood{.min_noise_variance = 1e-12,
                                   .max_noise_variance = 1.0,
                                   .length_scale_prior_median = 0.5,
                                   .length_scale_prior_sigma = 1.5,
                                   .max_noise_to_signal = 1.0};

  AcquisitionSettings acquisition;
  AcquisitionSearch search = AcquisitionSearch::continuous;
  std::vector<int> grid_steps;       // per dimension; empty = grid_steps_per_dimension for all
  int grid_steps_per_dimension = 20;
  ContinuousSearchSettings continuous;
  // Continuous search only: keep it to a TuRBO-style trust region around the best sample.
  TrustRegionSettings trust_region;
  // A suggestion closer than this (Euclidean, unit cube) to an observed point would repeat a
  // trial the model should already know; unless the fitted noise is at least
  // repeat_noise_variance (then a repeat can tell noise from signal), the most uncertain
  // point is suggested instead. 0 switches the guard off. Kept tiny: converging on a minimum
  // needs samples closer than 1e-3 (Branin's regret 1e-6 is a unit-cube step of ~3e-5), and
  // 1e-3 cost Branin's median regret a factor of 3 in `bench bo`.
  double min_suggestion_distance = 1e-5;
  double repeat_noise_variance = 0.05;  // GP output units
  // The caller's resolution per dimension, in unit-cube units (optim fills it from the
  // scenario's grid resolution: 3 cm, t_n / 20; empty: none). A suggestion within
  // repeat_resolution x resolution of an observed point on every axis is the same trial to the
  // robot, so it is treated like a repeat above (0 switches this off).
  std::vector<double> resolution;
  double repeat_resolution = 0.5;

  InitialDesignType initial_design = InitialDesignType::sobol;
  int initial_points = 5;  // in addition to the caller's default point, if one is given

  StoppingSettings stopping;
  RecommendationType recommendation = RecommendationType::posterior_mean_at_samples;
  BatchLie batch_lie = BatchLie::constant_liar_min;  // measured best on the weight family (README)
  std::uint64_t seed = 0;
};

Settings paper_settings();
Settings default_settings();
// The presets' names, the default first: "default", "paper".
std::vector<std::string> preset_names();
// One of preset_names(); throws wbtune::Error otherwise.
Settings preset_settings(const std::string& name);

// Throws wbtune::Error naming the field for any inconsistent value.
void check_settings(const Settings& settings, int dimension);

// Enum names (as in the JSON form); from_string throws wbtune::Error "bo settings: <field> '<name>'
// is unknown; expected ..." for any other name.
std::string to_string(MeanType type);
std::string to_string(AcquisitionSearch search);
std::string to_string(RecommendationType type);
std::string to_string(BatchLie lie);
MeanType mean_type_from_string(const std::string& name);
AcquisitionSearch acquisition_search_from_string(const std::string& name);
RecommendationType recommendation_type_from_string(const std::string& name);
BatchLie batch_lie_from_string(const std::string& name);

}  // namespace wbtune::bo
