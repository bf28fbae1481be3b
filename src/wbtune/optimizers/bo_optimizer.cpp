#include "wbtune/optimizers/bo_optimizer.hpp"

#include "wbtune/bo/batch_proposal.hpp"
#include "wbtune/bo/bayesian_optimizer.hpp"
#include "wbtune/bo/grid.hpp"
#include "wbtune/common/error.hpp"
#include "wbtune/record/bo_settings_json.hpp"

#include <nlohmann/json.hpp>

namespace wbtune::optimizers {

namespace {

// Bayesian optimisation (bo/): the paper's Algorithm 1 or our default preset.
class BoOptimizer final : public Optimizer {
 public:
  BoOptimizer(const OptimizerRequest& r, bo::Settings settings)
      : bo_(bo::SearchSpace(r.lower, r.upper), std::move(settings), r.default_point), name_(r.identity.name()) {}
  std::string name() const override { return name_; }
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
  std::string stop_before_running() const override { return bo_.stop_before_running(); }
  std::optional<double> confidence() const override {
    if (!bo_.last_bo_suggestion()) return std::nullopt;
    return bo_.confidence();
  }
  std::optional<double> predicted_failure_probability() const override {
    if (!bo_.last_safety()) return std::nullopt;
    return bo_.last_safety()->failure_probability;
  }
  bool met_safety_bound() const override { return !bo_.last_safety() || bo_.last_safety()->meets_bound; }
  Eigen::VectorXd recommendation() const override { return bo_.recommendation(); }
  bool predict(const Eigen::MatrixXd& points, Eigen::VectorXd& mean, Eigen::VectorXd& variance) const override {
    bo_.predict(points, mean, variance);
    return true;
  }

 private:
  bo::BayesianOptimizer bo_;
  std::string name_;
};

bo::Settings settings_of(const std::string& settings, const std::string& preset) {
  return record::bo_settings_from_json(nlohmann::json::parse(settings), bo::preset_settings(preset));
}

// The paper's grid: a resolution per variable kind (3 cm, t_n / n_g), both bounds included, when
// the settings search a grid and give no steps of their own.
bool searches_the_problems_grid(const bo::Settings& settings, const OptimizerRequest& r) {
  return settings.search == bo::AcquisitionSearch::grid && settings.grid_steps.empty() && r.grid_steps.size();
}

// Refused before anything is allocated when it is too large (beyond ~8 variables).
void refuse_an_oversized_grid(const OptimizerRequest& r) {
  const std::string refusal = bo::grid_refusal(r.upper - r.lower, r.grid_steps, r.variable_names, r.identity.preset,
                                               "preset: default in the scenario, or --preset default");
  if (!refusal.empty()) throw Error(refusal);
}

}  // namespace

const std::vector<std::string>& bo_presets() {
  static const std::vector<std::string> presets = bo::preset_names();
  return presets;
}

void check_bo_settings(const std::string& settings, const std::string& preset) { (void)settings_of(settings, preset); }

void check_bo_problem(const OptimizerRequest& r) {
  const bo::Settings settings = settings_of(r.identity.settings, r.identity.preset);
  if (searches_the_problems_grid(settings, r)) refuse_an_oversized_grid(r);
}

std::unique_ptr<Optimizer> make_bo_optimizer(const OptimizerRequest& r) {
  bo::Settings settings = settings_of(r.identity.settings, r.identity.preset);
  settings.preset = r.identity.preset;
  settings.seed = r.seed;
  if (!r.may_stop) settings.stopping = {0.0, 0, 0, false};  // no confidence, iteration, stall or repeat stop
  if (settings.safety.floating_base_only) {  // resolved here: the engine knows no robot
    if (r.robot_can_fall)
      settings.safety.floating_base_only = false;
    else
      settings.safety.mode = bo::SafetyMode::off;
  }
  if (searches_the_problems_grid(settings, r)) {
    refuse_an_oversized_grid(r);
    for (double v : bo::grid_values(r.upper - r.lower, r.grid_steps)) settings.grid_steps.push_back(static_cast<int>(v));
  }
  if (settings.resolution.empty() && r.grid_steps.size() == r.upper.size() && r.upper.size() > 0) {
    // What the robot can tell apart (the scenario's grid resolution), for the repeat guard.
    for (Eigen::Index i = 0; i < r.grid_steps.size(); ++i) settings.resolution.push_back(r.grid_steps(i) / (r.upper(i) - r.lower(i)));
  }
  return std::make_unique<BoOptimizer>(r, std::move(settings));
}

}  // namespace wbtune::optimizers
