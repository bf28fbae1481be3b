#include "wbtune/optim/optimizer.hpp"

#include "wbtune/bo/batch_proposal.hpp"
#include "wbtune/bo/bayesian_optimizer.hpp"
#include "wbtune/bo/grid.hpp"
#include "wbtune/bo/random.hpp"
#include "wbtune/common/error.hpp"
#include "wbtune/common/optimizer_kinds.hpp"
#include "wbtune/common/text.hpp"
#include "wbtune/optim/builtin_optimizers.hpp"
#include "wbtune/optim/optimizer_registry.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>

namespace wbtune::optim {

namespace {

// Bayesian optimisation (bo/): the paper's Algorithm 1 or our default preset.
class BoOptimizer final : public Optimizer {
 public:
  BoOptimizer(const OptimizerRequest& r, bo::Settings settings)
      : bo_(bo::SearchSpace(r.lower, r.upper), std::move(settings), r.default_point) {}
  std::string name() const override { return "bo-" + bo_.settings().preset; }
  Eigen::VectorXd suggest() override { return bo_.suggest(); }
  std::vector<Suggestion> suggest_batch(int n) override {
    std::vector<Suggestion> batch;
    for (const bo::BatchPoint& p : bo::propose_batch(bo_, n)) batch.push_back({p.x, p.confidence});
    return batch;
  }
  std::vector<Suggestion> suggest_alongside(const Eigen::VectorXd& running, int n) override {
    std::vector<Suggestion> batch;
    for (const bo::BatchPoint& p : bo::propose_alongside(bo_, running, n)) batch.push_back({p.x, p.confidence});
    return batch;
  }
  void observe(const Eigen::VectorXd& omega, double cost) override { bo_.observe(omega, cost); }
  void observe_failed(const Eigen::VectorXd& omega, double cost) override { bo_.observe(omega, cost, true); }
  std::string stop_reason() const override { return bo_.stop_reason(); }
  std::optional<double> confidence() const override {
    if (!bo_.last_bo_suggestion()) return std::nullopt;
    return bo_.confidence();
  }
  Eigen::VectorXd recommendation() const override { return bo_.recommendation(); }
  bool predict(const Eigen::MatrixXd& points, Eigen::VectorXd& mean, Eigen::VectorXd& variance) const override {
    bo_.predict(points, mean, variance);
    return true;
  }

 private:
  bo::BayesianOptimizer bo_;
};

// Uniform random search within the bounds: the simplest baseline.
class RandomSearch final : public Optimizer {
 public:
  explicit RandomSearch(const OptimizerRequest& r) : lower_(r.lower), upper_(r.upper), random_(r.seed) {}
  std::string name() const override { return "random"; }
  Eigen::VectorXd suggest() override { return suggest_batch(1).front().omega; }
  // The same points, in the same order, whatever the batch size.
  std::vector<Suggestion> suggest_batch(int n) override {
    while (static_cast<int>(pending_.size()) < std::max(n, 1)) {
      Eigen::VectorXd x(lower_.size());
      for (Eigen::Index i = 0; i < x.size(); ++i) x(i) = random_.uniform(lower_(i), upper_(i));
      pending_.push_back(x);
    }
    std::vector<Suggestion> batch;
    for (int k = 0; k < std::max(n, 1); ++k) batch.push_back({pending_[static_cast<std::size_t>(k)], std::nullopt});
    return batch;
  }
  // Independent draws: running beside anything.
  std::vector<Suggestion> suggest_alongside(const Eigen::VectorXd& /*running*/, int n) override {
    if (n < 1) return {};
    alongside_ = true;
    return suggest_batch(n);
  }
  void observe(const Eigen::VectorXd& omega, double cost) override {
    // The oldest point handed out is the one observed, except for the caller's nominal trial:
    // it comes first, before anything was handed out or beside the draws of suggest_alongside.
    if (alongside_)
      alongside_ = false;
    else if (!pending_.empty())
      pending_.pop_front();
    if (cost < best_cost_) {
      best_cost_ = cost;
      best_ = omega;
    }
  }
  Eigen::VectorXd recommendation() const override {
    if (best_.size() == 0) throw Error("random search: nothing observed yet");
    return best_;
  }

 private:
  Eigen::VectorXd lower_, upper_;
  bo::Random random_;
  std::deque<Eigen::VectorXd> pending_;  // drawn, not yet observed
  bool alongside_ = false;               // drawn beside a point that is observed first
  Eigen::VectorXd best_;
  double best_cost_ = std::numeric_limits<double>::infinity();
};

}  // namespace

std::unique_ptr<Optimizer> make_random_search(const OptimizerRequest& r) { return std::make_unique<RandomSearch>(r); }

std::unique_ptr<Optimizer> make_bo_optimizer(const OptimizerRequest& r, const std::string& preset) {
  nlohmann::json j = r.bo_overrides.is_null() ? nlohmann::json::object() : r.bo_overrides;
  bo::Settings settings = bo::settings_from_json(j, bo::preset_settings(preset));
  settings.preset = preset;
  settings.seed = r.seed;
  if (settings.search == bo::AcquisitionSearch::grid && settings.grid_steps.empty() && r.grid_steps.size()) {
    // The paper's grid: a resolution per variable kind (3 cm, t_n / n_g), both bounds included,
    // refused before anything is allocated when it is too large (beyond ~8 variables).
    const std::string refusal = bo::grid_refusal(r.upper - r.lower, r.grid_steps, r.variable_names, preset, "--preset default");
    if (!refusal.empty()) throw Error(refusal);
    for (double v : bo::grid_values(r.upper - r.lower, r.grid_steps)) settings.grid_steps.push_back(static_cast<int>(v));
  }
  if (settings.resolution.empty() && r.grid_steps.size() == r.upper.size() && r.upper.size() > 0) {
    // What the robot can tell apart (the scenario's grid resolution), for the repeat guard.
    for (Eigen::Index i = 0; i < r.grid_steps.size(); ++i) settings.resolution.push_back(r.grid_steps(i) / (r.upper(i) - r.lower(i)));
  }
  return std::make_unique<BoOptimizer>(r, std::move(settings));
}

const std::vector<std::string>& optimizer_kinds() { return wbtune::optimizer_kinds(); }

std::unique_ptr<Optimizer> make_optimizer(const OptimizerRequest& r) {
  if (const OptimizerKind* kind = find_optimizer_kind(r.kind)) return kind->make(r);
  const std::string expected = joined(optimizer_kind_names());
  throw Error("unknown optimizer '" + r.kind + "' (expected one of " + expected + ")");
}

}  // namespace wbtune::optim
