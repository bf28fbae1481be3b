// Batch proposals (bo/batch_proposal.hpp): the batch starts with the optimiser's own
// suggestion and leaves the optimiser as it was; during the design its points are the design's;
// later points are the suggestions of a copy that believed the lies, hand-checked here against
// such a copy; the lies are what Ginsbourger et al. define; batch BO on Branin still converges.
#include "wbtune/bo/batch_proposal.hpp"
#include "wbtune/bo/benchmark_functions.hpp"
#include "wbtune/common/error.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>

using namespace wbtune::bo;

namespace {

BayesianOptimizer observed_branin(Settings settings, int samples) {
  const auto f = branin();
  settings.seed = 7;
  BayesianOptimizer bo(SearchSpace(f.lower, f.upper), settings, Eigen::Vector2d(1.0, 2.0));
  for (int i = 0; i < samples; ++i) {
    const Eigen::VectorXd x = bo.suggest();
    bo.observe(x, f.f(x));
  }
  return bo;
}

}  // namespace

TEST(BatchProposal, FirstPointIsTheSuggestionAndTheOptimiserIsUnchanged) {
  BayesianOptimizer bo = observed_branin(default_settings(), 8);
  BayesianOptimizer twin = BayesianOptimizer::from_state(bo.state());
  const std::vector<BatchPoint> batch = propose_batch(bo, 4);
  ASSERT_EQ(batch.size(), 4u);
  EXPECT_EQ(batch[0].x, twin.suggest());
  ASSERT_TRUE(batch[0].confidence.has_value());
  EXPECT_EQ(*batch[0].confidence, twin.confidence());
  EXPECT_EQ(bo.evaluation_count(), 8u);
  EXPECT_EQ(bo.suggest(), batch[0].x) << "suggest() is still idempotent";
}

TEST(BatchProposal, LaterPointsAreTheBelieversSuggestions) {
  for (BatchLie lie : {BatchLie::kriging_believer, BatchLie::constant_liar_min, BatchLie::constant_liar_max}) {
    Settings settings = default_settings();
    settings.batch_lie = lie;
    BayesianOptimizer bo = observed_branin(settings, 8);
    BayesianOptimizer believer = bo;
    const std::vector<BatchPoint> batch = propose_batch(bo, 3);
    ASSERT_EQ(batch.size(), 3u) << to_string(lie);
    for (std::size_t k = 0; k < batch.size(); ++k) {
      const Eigen::VectorXd x = believer.suggest();
      EXPECT_EQ(batch[k].x, x) << to_string(lie) << " point " << k;
      believer.observe(x, batch_lie(believer, x));
    }
    for (std::size_t a = 0; a < batch.size(); ++a)
      for (std::size_t b = a + 1; b < batch.size(); ++b) EXPECT_GT((batch[a].x - batch[b].x).norm(), 1e-6) << to_string(lie);
  }
}

TEST(BatchProposal, LiesAreThePosteriorMeanOrTheExtremesOfTheObservedCosts) {
  Settings settings = default_settings();
  EXPECT_EQ(settings.batch_lie, BatchLie::constant_liar_min) << "the default, measured best (README)";
  settings.batch_lie = BatchLie::kriging_believer;
  BayesianOptimizer bo = observed_branin(settings, 8);
  double lowest = std::numeric_limits<double>::infinity(), highest = -lowest;
  for (const Observation& o : bo.observations()) {
    lowest = std::min(lowest, o.y);
    highest = std::max(highest, o.y);
  }
  const Eigen::VectorXd x = Eigen::Vector2d(3.0, 4.0);
  Eigen::VectorXd mean, variance;
  bo.predict(x.transpose(), mean, variance);
  EXPECT_DOUBLE_EQ(batch_lie(bo, x), std::clamp(mean(0), lowest, highest));
  settings.batch_lie = BatchLie::constant_liar_min;
  EXPECT_DOUBLE_EQ(batch_lie(observed_branin(settings, 8), x), lowest);
  settings.batch_lie = BatchLie::constant_liar_max;
  EXPECT_DOUBLE_EQ(batch_lie(observed_branin(settings, 8), x), highest);
}

TEST(BatchProposal, DuringTheDesignTheBatchIsTheNextDesignPoints) {
  const auto f = branin();
  Settings settings = default_settings();
  settings.seed = 3;
  BayesianOptimizer bo(SearchSpace(f.lower, f.upper), settings, Eigen::Vector2d(1.0, 2.0));
  BayesianOptimizer sequential = bo;
  bo.observe(Eigen::Vector2d(1.0, 2.0), f.f(Eigen::Vector2d(1.0, 2.0)));
  sequential.observe(Eigen::Vector2d(1.0, 2.0), f.f(Eigen::Vector2d(1.0, 2.0)));
  const std::vector<BatchPoint> batch = propose_batch(bo, 3);
  for (const BatchPoint& p : batch) {
    const Eigen::VectorXd x = sequential.suggest();
    EXPECT_EQ(p.x, x);
    EXPECT_FALSE(p.confidence.has_value()) << "a design point has no confidence";
    sequential.observe(x, f.f(x));
  }
}

TEST(BatchProposal, AlongsideAPointNotYetObservedComeTheDesignPointsAfterIt) {
  const auto f = branin();
  Settings settings = default_settings();
  settings.seed = 3;
  const Eigen::Vector2d nominal(1.0, 2.0);
  BayesianOptimizer bo(SearchSpace(f.lower, f.upper), settings, nominal);
  BayesianOptimizer sequential = bo;
  const std::vector<BatchPoint> beside = propose_alongside(bo, nominal, 2);
  EXPECT_EQ(bo.evaluation_count(), 0u);
  ASSERT_EQ(beside.size(), 2u);
  EXPECT_EQ(sequential.suggest(), nominal);
  sequential.observe(nominal, f.f(nominal));
  for (const BatchPoint& p : beside) {
    const Eigen::VectorXd x = sequential.suggest();
    EXPECT_EQ(p.x, x);
    sequential.observe(x, f.f(x));
  }
  EXPECT_TRUE(propose_alongside(bo, nominal, 0).empty());
}

// The paper preset's grid search converges on one grid point: a second copy of it in the same
// batch would be the same deterministic trial twice, so the batch ends before it.
TEST(BatchProposal, ABatchNeverHoldsThePointTwice) {
  const auto f = six_hump_camel();
  BayesianOptimizer bo(SearchSpace(f.lower, f.upper), paper_settings(), Eigen::Vector2d(0.5, 0.5));
  for (int round = 0; round < 12; ++round) {
    const std::vector<BatchPoint> batch = propose_batch(bo, 3);
    for (std::size_t a = 0; a < batch.size(); ++a)
      for (std::size_t b = a + 1; b < batch.size(); ++b) EXPECT_NE(batch[a].x, batch[b].x) << "round " << round;
    for (const BatchPoint& p : batch) bo.observe(p.x, f.f(p.x));
  }
  EXPECT_GT(bo.evaluation_count(), 12u);
}

TEST(BatchProposal, BatchBoFindsBraninsMinimum) {
  const auto f = branin();
  Settings settings = default_settings();
  settings.seed = 11;
  BayesianOptimizer bo(SearchSpace(f.lower, f.upper), settings, Eigen::Vector2d(1.0, 2.0));
  while (bo.evaluation_count() < 40)
    for (const BatchPoint& p : propose_batch(bo, 4)) bo.observe(p.x, f.f(p.x));
  EXPECT_LT(f.f(bo.best().x) - f.minimum, 1e-2);
}

TEST(BatchProposal, ABatchOfNoPointsIsAnError) {
  BayesianOptimizer bo = observed_branin(default_settings(), 3);
  EXPECT_THROW(propose_batch(bo, 0), wbtune::Error);
}
