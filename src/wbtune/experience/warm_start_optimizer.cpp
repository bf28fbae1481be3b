#include "wbtune/experience/warm_start_optimizer.hpp"

#include "wbtune/common/error.hpp"

namespace wbtune::experience {

WarmStartOptimizer::WarmStartOptimizer(std::unique_ptr<optimizers::Optimizer> inner, ContextualModel model, Eigen::VectorXd context,
                                       WarmStartSettings settings, std::vector<bool> reflected_axes)
    : inner_(std::move(inner)),
      model_(std::move(model)),
      context_(std::move(context)),
      settings_(settings),
      reflected_(std::move(reflected_axes)) {
  if (!inner_) throw Error("warm start: no optimiser to wrap");
  if (!reflected_.empty() && static_cast<Eigen::Index>(reflected_.size()) != model_.boxes().omega_low.size())
    throw Error("warm start: " + std::to_string(reflected_.size()) + " reflection flags for " +
                std::to_string(model_.boxes().omega_low.size()) + " variables");
  if (settings_.max_warm_trials < 0 || !(settings_.min_success_probability >= 0.0 && settings_.min_success_probability <= 1.0))
    throw Error("warm start: max_warm_trials must be >= 0 and min_success_probability in [0, 1]");
}

bool WarmStartOptimizer::warm() const { return !succeeded_ && !handed_over_ && warm_trials_ < settings_.max_warm_trials; }

Eigen::VectorXd WarmStartOptimizer::crossed(const Eigen::VectorXd& x) const {
  Eigen::VectorXd out = x;
  const ModelBoxes& b = model_.boxes();
  for (std::size_t i = 0; i < reflected_.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    if (reflected_[i]) out(k) = b.omega_low(k) + b.omega_high(k) - x(k);
  }
  return out;
}

std::optional<Eigen::VectorXd> WarmStartOptimizer::warm_point() {
  if (pending_) return pending_;
  if (!warm()) return std::nullopt;
  last_ = model_.best(context_);
  if (last_->success_probability < settings_.min_success_probability) {
    handed_over_ = true;  // the model knows of nothing likely to work here: the optimiser explores
    return std::nullopt;
  }
  ++warm_trials_;
  pending_ = crossed(last_->omega).cwiseMax(model_.boxes().omega_low).cwiseMin(model_.boxes().omega_high);
  return pending_;
}

Eigen::VectorXd WarmStartOptimizer::suggest() {
  if (const std::optional<Eigen::VectorXd> point = warm_point()) {
    last_was_warm_ = true;
    return *point;
  }
  last_was_warm_ = false;
  return inner_->suggest();
}

std::vector<optimizers::Suggestion> WarmStartOptimizer::suggest_batch(int n) {
  if (const std::optional<Eigen::VectorXd> point = warm_point()) {
    last_was_warm_ = true;
    return {{*point, std::nullopt}};
  }
  last_was_warm_ = false;
  return inner_->suggest_batch(n);
}

std::vector<optimizers::Suggestion> WarmStartOptimizer::suggest_alongside(const Eigen::VectorXd& running, int n) {
  if (n < 1) return {};
  if (const std::optional<Eigen::VectorXd> point = warm_point()) {
    last_was_warm_ = true;
    return {{*point, std::nullopt}};
  }
  last_was_warm_ = false;
  return inner_->suggest_alongside(running, n);
}

void WarmStartOptimizer::observe_facts(const Eigen::VectorXd& omega, const optimizers::TrialFacts& facts) {
  inner_->observe_facts(omega, facts);
  succeeded_ = succeeded_ || facts.success;
  if (!warm()) return;  // after the hand-over the model is not asked again: no need to grow it
  model_.add({crossed(omega), context_, facts.closest_goal_error_m, facts.success, facts.failed});
}

optimizers::TrialFacts trial_facts(const record::TrialRecord& record) {
  return {record.success, record.failure.has_value(), record.closest_goal_error_m};
}

}  // namespace wbtune::experience
