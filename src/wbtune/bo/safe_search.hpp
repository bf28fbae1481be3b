#pragma once
// Safe exploration: the next trial only where the failure classifier (failure_classifier.hpp)
// predicts a failure probability at most the user's bound, with the objective's acquisition
// choosing among those points (the constraint of SafeOpt, Berkenkamp et al. 2016/2021, on a
// classifier of crashes as in Marco et al., RA-L 2021, where a failed trial has no cost of its
// own). Modes:
//   off     - no classifier (the paper's preset);
//   bound   - candidates everywhere in the search region, kept when P(fail) <= bound;
//   expand  - as bound, but candidates only within expansion_radius (unit cube, on every axis)
//             of a trial that did not fail: the safe set grows outwards from the trials known
//             to be safe (SafeOpt's expansion; the nominal trial first when it did not fail).
//             While every trial has failed there is nothing to expand from, and it searches as
//             bound does.
// When no candidate meets the bound, the least risky informative point: among the candidates
// whose P(fail) is within risk_tolerance of the lowest, the acquisition's best; the choice
// says so (SafeChoice::meets_bound), and the optimiser's caller reports it.
// Applied by BayesianOptimizer::suggest to the acquisition's optimum and to every initial
// design point after the first trial (a space-filling point that the trials so far predict to
// fail is replaced by the most uncertain safe point).
#include "wbtune/bo/acquisition.hpp"
#include "wbtune/bo/acquisition_search.hpp"
#include "wbtune/bo/failure_classifier.hpp"
#include "wbtune/bo/gaussian_process.hpp"
#include "wbtune/bo/random.hpp"
#include "wbtune/bo/trust_region.hpp"

#include <Eigen/Core>

#include <functional>
#include <string>
#include <vector>

namespace wbtune::bo {

enum class SafetyMode { off, bound, expand };
std::string to_string(SafetyMode mode);
SafetyMode safety_mode_from_string(const std::string& name);

struct SafetySettings {
  SafetyMode mode = SafetyMode::expand;
  // Only for robots that can fall (a floating base). The engine knows no robot: it applies
  // safety only once this is false, and the optimiser's caller resolves it (optimizers/
  // bo_optimizer.cpp: false for a floating base, else mode off). Used alone (Python, tests, test
  // functions), set it false to have safety.
  bool floating_base_only = true;
  double max_failure_probability = 0.2;
  double expansion_radius = 0.2;  // expand mode, unit cube
  double risk_tolerance = 0.05;   // when no candidate meets the bound
  double latent_variance = 4.0;   // the classifier's prior variance (probit units)
  int candidates = 4000;          // uniform random candidates (plus perturbations of safe trials)
};

// Whether the engine applies it: mode not off, and floating_base_only resolved to false.
inline bool safety_applies(const SafetySettings& s) { return s.mode != SafetyMode::off && !s.floating_base_only; }

// Throws wbtune::Error "bo settings: safety.<field> ..." for an inconsistent value.
void check_settings(const SafetySettings& settings);

struct SafeChoice {
  AcquisitionMinimum minimum;
  double failure_probability = 0.0;
  bool meets_bound = true;
  int safe_candidates = 0;  // candidates that met the bound
};

// Candidate points (unit cube rows) for `settings.mode`: uniform in `region` (the unit cube when
// null) and Gaussian perturbations at log-uniform scales of the trials that did not fail
// (`inputs` rows whose `failed` flag is false), or for expand the perturbations alone, kept
// within expansion_radius of their trial.
Eigen::MatrixXd safe_candidates(const SafetySettings& settings, const Eigen::MatrixXd& inputs,
                                const std::vector<bool>& failed, Random& random, const UnitBox* region);

// The acquisition's best candidate with P(fail) <= bound, skipping those `excluded` refuses
// (repeats of a trial); otherwise the least risky informative one.
SafeChoice choose_safe_point(const GaussianProcess& gp, const Acquisition& acquisition, const FailureClassifier& classifier,
                             const Eigen::MatrixXd& candidates, const SafetySettings& settings,
                             const std::function<bool(const Eigen::VectorXd&)>& excluded);

}  // namespace wbtune::bo
