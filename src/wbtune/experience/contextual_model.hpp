#pragma once
// What earlier runs learned, as one model over the trial's omega AND the disturbance instance's
// context c (scenario/scenario_context.hpp): the probability that omega succeeds in context c.
//
// Why not the cost: each run normalises its cost by its own nominal trial (paper eq. 12), whose
// cost changes with the context, so normalised costs of two instances are on different scales
// and a trial's raw cost mixes tracking, energy and goal terms whose balance moves with the
// disturbance. What carries over from one instance to the next, in metres and as the user's
// question, is how close the hand came to its goal and whether the robot stayed up. So:
//   g(omega, c) = log(closest goal error / goal tolerance)   (success <=> g <= 0)
// is modelled by a GP regression over the unit cube of (omega, c), Matern 5/2 with one length
// scale per dimension (the context's own, learned with the rest by maximum likelihood), and the
// trials that failed (fell, QP failure, diverged) by a GP classifier over the same inputs
// (bo/failure_classifier.hpp). A trial succeeds with probability
//   P(success | omega, c) = Phi(-mu_g / sqrt(var_g + noise)) * (1 - P(fail | omega, c)).
// Hyperparameters are fitted once, on the experience; trials of the current run added later
// (add()) refit the posteriors with them (O(n^2) for the GP, Laplace's Newton steps for the
// classifier), which keeps an iteration to tens of milliseconds with hundreds of trials.
//
// best(c) maximises P(success | omega, c) over omega in the box with c fixed: the best of
// candidates (quasi-random points, the omegas of earlier successes) refined by NLopt's BOBYQA.
// Maximising a probability of reaching a fixed target explores by itself: where the mean misses
// the goal, more uncertainty means more chance.
// Errors: inputs of the wrong size, outside their boxes or not finite, an empty experience:
// wbtune::Error naming what and the value.
#include "wbtune/bo/failure_classifier.hpp"
#include "wbtune/bo/gaussian_process.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <optional>
#include <vector>

namespace wbtune::experience {

// One trial as the model sees it (real units).
struct ContextualSample {
  Eigen::VectorXd omega;
  Eigen::VectorXd context;
  std::optional<double> closest_goal_error_m;  // none: ended before its first control step
  bool success = false;
  bool failed = false;  // fell, QP failure, diverged
};

struct ModelBoxes {
  Eigen::VectorXd omega_low, omega_high;
  Eigen::VectorXd context_low, context_high;
  double goal_tolerance = 0.03;  // m
};

struct Recommendation {
  Eigen::VectorXd omega;              // real units
  double success_probability = 0.0;   // as the model predicts it
  double goal_error_m = 0.0;          // predicted median of the closest goal error
};

class ContextualModel {
 public:
  // Fits the hyperparameters on `samples` (at least one with a goal error). `seed` makes the
  // fit's restarts and best()'s candidates reproducible.
  ContextualModel(ModelBoxes boxes, const std::vector<ContextualSample>& samples, std::uint64_t seed = 1);

  // One more trial (the current run's), hyperparameters kept.
  void add(const ContextualSample& sample);

  std::size_t sample_count() const { return samples_.size(); }
  const ModelBoxes& boxes() const { return boxes_; }
  // The fitted length scales in unit-cube units: omega's, then the context's.
  const Eigen::VectorXd& length_scales() const { return gp_.kernel().length_scales(); }

  Eigen::VectorXd success_probability(const Eigen::MatrixXd& omegas, const Eigen::VectorXd& context) const;
  // The most probable success in `context`.
  Recommendation best(const Eigen::VectorXd& context) const;

 private:
  Eigen::VectorXd unit_input(const Eigen::VectorXd& omega, const Eigen::VectorXd& context, const char* what) const;
  // The unit inputs and g of the samples that have a goal error (the GP's data).
  void goal_samples(Eigen::MatrixXd& x, Eigen::VectorXd& y) const;
  void fit_hyperparameters();
  void refit_posteriors();
  void refit_classifier();
  Eigen::VectorXd unit_success(const Eigen::MatrixXd& unit_omegas, const Eigen::VectorXd& unit_context) const;

  ModelBoxes boxes_;
  std::uint64_t seed_;
  std::vector<ContextualSample> samples_;
  Eigen::MatrixXd inputs_;    // unit (omega, c), one row per sample
  bo::GaussianProcess gp_;    // of g over the samples with a goal error
  double mean_ = 0.0;         // the GP's constant mean (generalised least squares)
  std::optional<bo::FailureClassifier> failures_;  // none while no trial failed (or all did)
  std::vector<Eigen::VectorXd> classifier_scales_;
  std::optional<bo::Kernel> classifier_kernel_;  // chosen at the first fit with both outcomes
};

}  // namespace wbtune::experience
