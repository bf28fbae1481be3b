#pragma once
// The whole state of a BayesianOptimizer (bayesian_optimizer.hpp) as plain data: what it was
// built with (settings, box, default point), its initial design, every sample, the GP's
// hyperparameters, the random-number state and the suggestions it has handed out. state()
// gives it and from_state() rebuilds an optimiser from it that produces exactly the
// suggestions the original would have produced. The trust region (trust_region.hpp) is not in
// it: that is a pure function of the samples, replayed from them.
// from_state() checks every field (errors "bo state: <field> ..."); its JSON form, the saved
// optimiser of the Python module: record/bo_state_json.hpp.
#include "wbtune/bo/settings.hpp"

#include <Eigen/Core>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace wbtune::bo {

struct Observation {
  Eigen::VectorXd x;  // real units
  double y;
  bool failed = false;  // the caller's flag: the trial ended abnormally (settings.failures)
};

// What the last BO step (not a design point) decided.
struct BoSuggestion {
  Eigen::VectorXd x;          // real units
  double confidence = 0.0;    // percent, (1 - variance / prior variance) x 100
  // Posterior at x in the caller's output units. With output warping these are the GP mean
  // mapped back (the posterior median) and the delta-method variance.
  double mean = 0.0;
  double variance = 0.0;      // latent (noise-free)
  double acquisition = 0.0;   // in GP units
  double kappa = 0.0;
  int iteration = 0;          // the i used in the kappa schedule
};

// The GP's hyperparameters when the state was taken (GP output units).
struct BoHyperparameters {
  Eigen::VectorXd length_scales;  // unit-cube units; one per dimension, or one shared
  double signal_variance = 1.0;
  double noise_variance = 0.0;
  // Informative only: the diagonal jitter then in use. from_state() does not read it; the GP
  // rebuilds it deterministically from settings.jitter and the samples.
  double jitter = 0.0;
};

struct BoState {
  Settings settings;
  Eigen::VectorXd lower, upper;  // the search space (real units)
  std::optional<Eigen::VectorXd> default_point;
  std::vector<Eigen::VectorXd> design;  // unit cube: the default point first, then quasi-random points
  std::vector<Observation> samples;     // in the order observed
  std::size_t believed = 0;             // the last samples that are a batch's lies (observe_believed)
  BoHyperparameters hyperparameters;
  long samples_at_last_fit = -1;           // sample count at the last likelihood fit; -1: none yet
  std::string random_state;                // Random::state()
  std::optional<Eigen::VectorXd> pending;  // handed out by suggest() and not yet observed
  long pending_repeats = -1;  // the sample whose trial pending's acquisition optimum repeated, or -1
  std::optional<BoSuggestion> last_bo;
};

}  // namespace wbtune::bo
