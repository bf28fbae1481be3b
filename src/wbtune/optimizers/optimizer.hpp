#pragma once
// What the task optimisation loop needs from an optimiser, whatever its kind (ask-tell):
// Bayesian optimisation, random search, and the baselines of the sample-efficiency benchmark
// all sit behind this one interface, so they are compared on exactly the same trials.
#include "wbtune/optimizers/optimizer_identity.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace wbtune::optimizers {

// One point an optimiser proposes.
struct Suggestion {
  Eigen::VectorXd omega;             // real units, inside the bounds
  std::optional<double> confidence;  // BO's in this point (percent), none for other optimisers
};

// What a trial showed beyond its cost, for an optimiser that learns from it across disturbance
// instances (experience/warm_start_optimizer.hpp); the others ignore it.
struct TrialFacts {
  bool success = false;
  bool failed = false;                         // fell, QP failure, diverged
  std::optional<double> closest_goal_error_m;  // none: ended before its first control step
};

class Optimizer {
 public:
  virtual ~Optimizer() = default;
  virtual std::string name() const = 0;
  // Next omega to try (real units, inside the bounds).
  virtual Eigen::VectorXd suggest() = 0;
  // Points to run at the same time (`optimize --parallel N`), before any of their costs is
  // known; the caller observes each of them, in this order, before it asks again. At least one
  // and at most n: fewer where the method cannot propose more without results. BO proposes n
  // (bo/batch_proposal.hpp), random search n, CMA-ES the rest of its generation; the NLopt
  // methods, which ask for one point after the other, and any optimiser that does not say
  // otherwise propose one.
  virtual std::vector<Suggestion> suggest_batch(int /*n*/) { return {{suggest(), confidence()}}; }
  // Up to n points to run beside `running`, a point not yet observed whose cost will be
  // observed first, before these (the caller's nominal trial, so that it does not run alone).
  // Empty (the default) when the method needs that cost first. BO proposes them as if the cost
  // were known (bo/batch_proposal.hpp), random search draws them.
  virtual std::vector<Suggestion> suggest_alongside(const Eigen::VectorXd& /*running*/, int /*n*/) { return {}; }
  virtual void observe(const Eigen::VectorXd& omega, double cost) = 0;
  // A trial that ended abnormally (fall, instability, QP failure): `cost` is the scenario's
  // penalty. BO's default preset models such trials itself (bo/failure_imputation.hpp); the
  // other optimisers see the penalty as a cost.
  virtual void observe_failed(const Eigen::VectorXd& omega, double cost) { observe(omega, cost); }
  void observe_trial(const Eigen::VectorXd& omega, double cost, bool failed) {
    if (failed)
      observe_failed(omega, cost);
    else
      observe(omega, cost);
  }
  // Called after observe()/observe_failed() for the same omega, with what else the trial showed.
  virtual void observe_facts(const Eigen::VectorXd& /*omega*/, const TrialFacts& /*facts*/) {}
  // Empty while the optimiser wants more trials; otherwise why it is done.
  virtual std::string stop_reason() const { return {}; }
  // Asked after suggest(): non-empty when the point just suggested should not be run, and the
  // run ends before it (BO: its acquisition's optimum repeats a trial; bo/stopping_criteria.hpp).
  virtual std::string stop_before_running() const { return {}; }
  // BO's confidence in its last suggestion (percent, paper eq. 14); none for other optimisers.
  virtual std::optional<double> confidence() const { return std::nullopt; }
  // The failure probability the optimiser predicted for its last suggestion, and whether it met
  // the user's bound (bo/safe_search.hpp); none for an optimiser without a failure model.
  virtual std::optional<double> predicted_failure_probability() const { return std::nullopt; }
  virtual bool met_safety_bound() const { return true; }
  // The omega it would settle on now.
  virtual Eigen::VectorXd recommendation() const = 0;
  // Surrogate posterior at points (rows, real units), for plots; false if there is no surrogate.
  virtual bool predict(const Eigen::MatrixXd& /*points*/, Eigen::VectorXd& /*mean*/, Eigen::VectorXd& /*variance*/) const {
    return false;
  }
};

// What an optimiser is built for: which one (its identity, optimizer_identity.hpp) and the
// problem it tunes.
struct OptimizerRequest {
  OptimizerIdentity identity;     // from identify_optimizer (optimizer_registry.hpp)
  Eigen::VectorXd lower, upper;   // bounds, real units
  Eigen::VectorXd grid_steps;     // per-variable grid resolution (paper preset's grid)
  std::vector<std::string> variable_names;  // for messages (empty: "variable i")
  Eigen::VectorXd default_point;  // the nominal omega, already observed by the caller
  std::uint64_t seed = 1;
  // False for benchmark runs, which spend their whole budget: an optimiser whose stop rule is
  // one of its settings (BO's confidence and iteration limits) then never stops by itself.
  bool may_stop = true;
  // The robot has a floating base, so a trial can end in a fall: BO's default preset then keeps
  // its trials where its failure classifier predicts few (bo/safe_search.hpp).
  bool robot_can_fall = false;
};

// The registry's factory for request.identity.kind (optimizer_registry.hpp); throws
// wbtune::Error when the optimiser cannot run on the request (the paper's grid beyond its
// budget). Every kind uses `seed` for all its randomness, so a run is reproducible.
std::unique_ptr<Optimizer> make_optimizer(const OptimizerRequest& request);

}  // namespace wbtune::optimizers
