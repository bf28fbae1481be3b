// Failed trials (bo/failure_imputation.hpp): the imputed costs by hand, and the property the
// rule exists for: with the default preset, the penalty a caller gives failed trials does not
// change a single suggestion as long as one trial has succeeded.
#include "wbtune/bo/bayesian_optimizer.hpp"
#include "wbtune/bo/failure_imputation.hpp"
#include "wbtune/common/error.hpp"
#include "wbtune/record/bo_state_json.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace wbtune::bo;

TEST(FailureImputation, FailedCostsBecomeTheWorstSuccessfulCost) {
  const std::vector<double> costs{2.0, 10.0, 0.5, 3.0, 100.0};
  const std::vector<bool> failed{false, true, false, false, true};
  EXPECT_EQ(imputed_costs(costs, failed, FailureImputation::worst_success), (std::vector<double>{2.0, 3.0, 0.5, 3.0, 3.0}));
  EXPECT_EQ(imputed_costs(costs, failed, FailureImputation::none), costs);
}

TEST(FailureImputation, AllFailedKeepsTheCostsAndLengthsMustMatch) {
  const std::vector<double> costs{10.0, 12.0};
  EXPECT_EQ(imputed_costs(costs, {true, true}, FailureImputation::worst_success), costs);
  EXPECT_THROW(imputed_costs(costs, {true}, FailureImputation::worst_success), wbtune::Error);
  EXPECT_THROW(failure_imputation_from_string("clip"), wbtune::Error);
  EXPECT_EQ(failure_imputation_from_string(to_string(FailureImputation::worst_success)), FailureImputation::worst_success);
}

namespace {

// A 2-D bowl whose right part "falls" (fails): the caller scores those trials at `penalty`.
std::vector<Eigen::VectorXd> run_with_penalty(double penalty, FailureImputation rule, int evaluations) {
  Settings settings = default_settings();
  settings.seed = 7;
  settings.failures = rule;
  BayesianOptimizer bo(SearchSpace(Eigen::Vector2d::Zero(), Eigen::Vector2d::Ones()), settings, Eigen::Vector2d(0.2, 0.8));
  std::vector<Eigen::VectorXd> suggestions;
  for (int i = 0; i < evaluations; ++i) {
    const Eigen::VectorXd x = bo.suggest();
    suggestions.push_back(x);
    const bool failed = x[0] > 0.6;
    const double cost = (x - Eigen::Vector2d(0.55, 0.3)).squaredNorm();
    bo.observe(x, failed ? std::max(cost, penalty) : cost, failed);
  }
  return suggestions;
}

}  // namespace

TEST(FailureImputation, DefaultPresetSuggestionsDoNotDependOnTheFailurePenalty) {
  const std::vector<Eigen::VectorXd> low = run_with_penalty(1.5, FailureImputation::worst_success, 16);
  const std::vector<Eigen::VectorXd> high = run_with_penalty(100.0, FailureImputation::worst_success, 16);
  int failures = 0;
  for (std::size_t i = 0; i < low.size(); ++i) {
    EXPECT_EQ(low[i], high[i]) << "suggestion " << i;
    failures += low[i][0] > 0.6;
  }
  EXPECT_GT(failures, 0) << "the run never met the failure region, so it tests nothing";
  // Without the rule the penalty does reach the model.
  const std::vector<Eigen::VectorXd> raw_low = run_with_penalty(1.5, FailureImputation::none, 16);
  const std::vector<Eigen::VectorXd> raw_high = run_with_penalty(100.0, FailureImputation::none, 16);
  bool differ = false;
  for (std::size_t i = 0; i < raw_low.size(); ++i) differ = differ || raw_low[i] != raw_high[i];
  EXPECT_TRUE(differ);
}

TEST(FailureImputation, FailureFlagsSurviveSaveAndRestore) {
  Settings settings = default_settings();
  settings.seed = 3;
  BayesianOptimizer bo(SearchSpace(Eigen::Vector2d::Zero(), Eigen::Vector2d::Ones()), settings);
  for (int i = 0; i < 8; ++i) {
    const Eigen::VectorXd x = bo.suggest();
    bo.observe(x, x[1] > 0.5 ? 10.0 : x.squaredNorm(), x[1] > 0.5);
  }
  // Through the saved form (JSON), as a file would hold it.
  BayesianOptimizer restored = BayesianOptimizer::from_state(wbtune::record::bo_state_from_json(wbtune::record::to_json(bo.state())));
  for (std::size_t i = 0; i < bo.observations().size(); ++i)
    EXPECT_EQ(restored.observations()[i].failed, bo.observations()[i].failed);
  EXPECT_EQ(restored.suggest(), bo.suggest());
  EXPECT_FALSE(bo.best().failed);
}
