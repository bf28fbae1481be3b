#pragma once
// What the task optimisation loop needs from an optimiser, whatever its kind (ask-tell):
// Bayesian optimisation, random search, and the baselines of the sample-efficiency benchmark
// all sit behind this one interface, so they are compared on exactly the same trials.
#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace wbtune::optim {

class Optimizer {
 public:
  virtual ~Optimizer() = default;
  virtual std::string name() const = 0;
  // Next omega to try (real units, inside the bounds).
  virtual Eigen::VectorXd suggest() = 0;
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
  // Empty while the optimiser wants more trials; otherwise why it is done.
  virtual std::string stop_reason() const { return {}; }
  // BO's confidence in its last suggestion (percent, paper eq. 14); none for other optimisers.
  virtual std::optional<double> confidence() const { return std::nullopt; }
  // The omega it would settle on now.
  virtual Eigen::VectorXd recommendation() const = 0;
  // Surrogate posterior at points (rows, real units), for plots; false if there is no surrogate.
  virtual bool predict(const Eigen::MatrixXd& /*points*/, Eigen::VectorXd& /*mean*/, Eigen::VectorXd& /*variance*/) const {
    return false;
  }
};

struct OptimizerRequest {
  std::string kind = "bo";        // one of optimizer_kinds()
  std::string preset = "paper";   // for kind bo: paper | default (bo-paper / bo-default fix it)
  nlohmann::json bo_overrides = nlohmann::json::object();
  Eigen::VectorXd lower, upper;   // bounds, real units
  Eigen::VectorXd grid_steps;     // per-variable grid resolution (paper preset's grid)
  Eigen::VectorXd default_point;  // the nominal omega, already observed by the caller
  std::uint64_t seed = 1;
};

// The names of every kind make_optimizer accepts (common/optimizer_kinds.hpp); each is
// registered, with its description and factory, in optimizer_registry.hpp. Every one uses
// `seed` for all its randomness, so a run is reproducible.
const std::vector<std::string>& optimizer_kinds();

// The registry's factory for request.kind; throws wbtune::Error for an unknown kind or preset.
std::unique_ptr<Optimizer> make_optimizer(const OptimizerRequest& request);

}  // namespace wbtune::optim
