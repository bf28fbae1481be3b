#pragma once
// Any optimiser, warm-started from experience (contextual_model.hpp): until the run's first
// success it proposes the omega the model finds most likely to succeed in this run's context,
// every trial of the run (the nominal one first) entering the model at that context; then, or
// once the model has had `max_warm_trials` without a success, or predicts no omega to succeed
// with probability `min_success_probability`, the wrapped optimiser takes over. The wrapped
// optimiser observes every trial from the start, so it continues from all the run's data.
// Batches: while warm, one point (the model's best) per batch, beside the nominal trial too.
// Asked again before the point it handed out is observed, it hands out the same point.
// `reflected_axes` (the benchmark's box reflections): the wrapped optimiser works in reflected
// coordinates, the model in real ones; points cross with lo + hi - x on those axes.
#include "wbtune/experience/contextual_model.hpp"
#include "wbtune/optimizers/optimizer.hpp"
#include "wbtune/record/trial_record.hpp"

#include <memory>
#include <optional>
#include <vector>

namespace wbtune::experience {

struct WarmStartSettings {
  int max_warm_trials = 5;
  double min_success_probability = 0.05;
};

class WarmStartOptimizer final : public optimizers::Optimizer {
 public:
  WarmStartOptimizer(std::unique_ptr<optimizers::Optimizer> inner, ContextualModel model, Eigen::VectorXd context,
                     WarmStartSettings settings = {}, std::vector<bool> reflected_axes = {});

  std::string name() const override { return inner_->name(); }
  Eigen::VectorXd suggest() override;
  std::vector<optimizers::Suggestion> suggest_batch(int n) override;
  std::vector<optimizers::Suggestion> suggest_alongside(const Eigen::VectorXd& running, int n) override;
  void observe(const Eigen::VectorXd& omega, double cost) override {
    pending_.reset();
    inner_->observe(omega, cost);
  }
  void observe_failed(const Eigen::VectorXd& omega, double cost) override {
    pending_.reset();
    inner_->observe_failed(omega, cost);
  }
  void observe_facts(const Eigen::VectorXd& omega, const optimizers::TrialFacts& facts) override;
  std::string stop_reason() const override { return warm() ? std::string() : inner_->stop_reason(); }
  std::string stop_before_running() const override { return last_was_warm_ ? std::string() : inner_->stop_before_running(); }
  std::optional<double> confidence() const override { return last_was_warm_ ? std::nullopt : inner_->confidence(); }
  std::optional<double> predicted_failure_probability() const override {
    return last_was_warm_ ? std::nullopt : inner_->predicted_failure_probability();
  }
  bool met_safety_bound() const override { return last_was_warm_ || inner_->met_safety_bound(); }
  Eigen::VectorXd recommendation() const override { return inner_->recommendation(); }
  bool predict(const Eigen::MatrixXd& points, Eigen::VectorXd& mean, Eigen::VectorXd& variance) const override {
    return inner_->predict(points, mean, variance);
  }

  // The model's proposals so far and what it predicted for the last one.
  int warm_trials() const { return warm_trials_; }
  const std::optional<Recommendation>& last_recommendation() const { return last_; }
  const ContextualModel& model() const { return model_; }

 private:
  bool warm() const;
  // The model's best (in the wrapped optimiser's coordinates), or none when it hands over.
  std::optional<Eigen::VectorXd> warm_point();
  Eigen::VectorXd crossed(const Eigen::VectorXd& x) const;  // real <-> reflected (an involution)

  std::unique_ptr<optimizers::Optimizer> inner_;
  ContextualModel model_;
  Eigen::VectorXd context_;
  WarmStartSettings settings_;
  std::vector<bool> reflected_;
  bool succeeded_ = false;
  bool handed_over_ = false;
  bool last_was_warm_ = false;
  int warm_trials_ = 0;
  std::optional<Recommendation> last_;
  std::optional<Eigen::VectorXd> pending_;  // handed out, not observed yet: asked again, the same point
};

// What the trial record says beyond the cost, for observe_facts.
optimizers::TrialFacts trial_facts(const record::TrialRecord& record);

}  // namespace wbtune::experience
