// make_optimizer builds every kind it lists, each keeps to the bounds and improves on a simple
// cost within a small budget, and an unknown kind is an error that lists the valid ones.
#include "../common/expect_error.hpp"
#include "wbtune/optimizers/optimizer_registry.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace wbtune::optimizers {
namespace {

OptimizerRequest request(const std::string& name) {
  OptimizerRequest r;
  r.identity = identify_optimizer({name, "default", "{}"});
  r.lower = Eigen::Vector2d(0.0, 0.25);
  r.upper = Eigen::Vector2d(0.25, 2.4);
  r.grid_steps = Eigen::Vector2d(0.03, 0.125);
  r.default_point = Eigen::Vector2d(0.125, 1.25);
  r.seed = 3;
  return r;
}

// A smooth bowl with its minimum 0 at (0.2, 0.6), inside the box.
double bowl(const Eigen::VectorXd& x) { return std::pow((x(0) - 0.2) / 0.25, 2) + std::pow((x(1) - 0.6) / 2.15, 2); }

TEST(MakeOptimizer, EveryListedKindRunsWithinTheBoundsAndImprovesOnTheNominal) {
  for (const std::string& kind : optimizer_names()) {
    const OptimizerRequest r = request(kind);
    std::unique_ptr<Optimizer> optimizer = make_optimizer(r);
    const double nominal = bowl(r.default_point);
    optimizer->observe(r.default_point, nominal);
    double best = nominal;
    for (int i = 0; i < 40 && optimizer->stop_reason().empty(); ++i) {
      const Eigen::VectorXd x = optimizer->suggest();
      ASSERT_TRUE((x.array() >= r.lower.array()).all() && (x.array() <= r.upper.array()).all()) << kind;
      const double y = bowl(x);
      optimizer->observe(x, y);
      best = std::min(best, y);
    }
    EXPECT_LT(best, 0.5 * nominal) << kind;
    // Every recommendation lies in the box; all but the paper's (the LCB argmin, which need not
    // be a sampled point) is the best point seen.
    const Eigen::VectorXd recommended = optimizer->recommendation();
    EXPECT_TRUE((recommended.array() >= r.lower.array()).all() && (recommended.array() <= r.upper.array()).all()) << kind;
    if (kind != "bo-paper") {
      EXPECT_LE(bowl(recommended), nominal) << kind;
    }
  }
}

TEST(MakeOptimizer, NamesSayWhichOptimiserAndPreset) {
  EXPECT_EQ(make_optimizer(request("bo"))->name(), "bo-default");
  EXPECT_EQ(make_optimizer(request("bo-paper"))->name(), "bo-paper");
  EXPECT_EQ(make_optimizer(request("bo-default"))->name(), "bo-default");
  for (const char* kind : {"cmaes", "random", "bobyqa", "sbplx", "neldermead", "crs2", "direct-l"})
    EXPECT_EQ(make_optimizer(request(kind))->name(), kind);
}

TEST(MakeOptimizer, TheDefaultPresetPredictsFailuresOnlyForARobotThatCanFall) {
  // The nominal trial and one failed trial observed: does the next suggestion carry a
  // prediction of its failure probability?
  const auto predicts = [](const std::string& name, bool can_fall) {
    OptimizerRequest r = request(name);
    r.robot_can_fall = can_fall;
    std::unique_ptr<Optimizer> optimizer = make_optimizer(r);
    optimizer->observe(r.default_point, 1.0);
    optimizer->observe_failed(optimizer->suggest(), 2.0);
    (void)optimizer->suggest();
    return optimizer->predicted_failure_probability().has_value();
  };
  EXPECT_TRUE(predicts("bo", true));
  EXPECT_FALSE(predicts("bo", false));
  EXPECT_FALSE(predicts("bo-paper", true)) << "the paper preset has no failure model";
  EXPECT_FALSE(predicts("random", true));
}

TEST(MakeOptimizer, UnknownKindListsTheValidOnes) {
  OptimizerRequest r = request("cmaes");
  r.identity.kind = "simplex";
  expect_error_mentioning([&] { make_optimizer(r); }, {"'simplex'", "bo-paper", "cmaes", "direct-l"});
}

}  // namespace
}  // namespace wbtune::optimizers

namespace wbtune::optimizers {
namespace {

TEST(MakeOptimizer, ThePaperGridIsRefusedBeyondItsBudgetAndTheDefaultPresetRuns) {
  // 12 variables at the paper's resolution: 9^12 points, far beyond the grid's 1e6.
  OptimizerRequest r;
  r.lower = Eigen::VectorXd::Zero(12);
  r.upper = Eigen::VectorXd::Constant(12, 0.24);
  r.grid_steps = Eigen::VectorXd::Constant(12, 0.03);
  r.default_point = Eigen::VectorXd::Constant(12, 0.12);
  for (int i = 0; i < 12; ++i) r.variable_names.push_back(std::to_string(i));
  r.identity = identify_optimizer({"bo-paper", std::nullopt, "{}"});
  expect_error_mentioning([&] { make_optimizer(r); }, {"optimisation.grid", "2.82e+11 points", "preset 'paper'", "--preset default"});
  r.identity = identify_optimizer({"bo", "paper", "{}"});
  expect_error_mentioning([&] { make_optimizer(r); }, {"optimisation.grid", "preset 'paper'"});
  r.identity = identify_optimizer({"bo", "default", "{}"});
  std::unique_ptr<Optimizer> bo = make_optimizer(r);
  bo->observe(r.default_point, 1.0);
  const Eigen::VectorXd x = bo->suggest();
  EXPECT_EQ(x.size(), 12);
  EXPECT_TRUE((x.array() >= r.lower.array()).all() && (x.array() <= r.upper.array()).all());
}

}  // namespace
}  // namespace wbtune::optimizers
