// Save/restore: a restored optimiser must produce exactly the suggestions of the original.
#include "wbtune/bo/bayesian_optimizer.hpp"
#include "wbtune/bo/benchmark_functions.hpp"

#include <gtest/gtest.h>

using namespace wbtune::bo;

namespace {

void expect_identical_continuation(BayesianOptimizer original, const BenchmarkFunction& f, int steps) {
  // Round-trip through text, as a file on disk would.
  BayesianOptimizer restored = BayesianOptimizer::from_json(nlohmann::json::parse(original.to_json().dump()));
  EXPECT_EQ(restored.to_json(), original.to_json());
  for (int i = 0; i < steps; ++i) {
    const Eigen::VectorXd a = original.suggest();
    const Eigen::VectorXd b = restored.suggest();
    ASSERT_EQ(a, b) << "step " << i;  // bit for bit
    EXPECT_EQ(original.confidence(), restored.confidence());
    original.observe(a, f.f(a));
    restored.observe(b, f.f(b));
  }
  EXPECT_EQ(original.recommendation(), restored.recommendation());
}

}  // namespace

TEST(OptimizerState, DefaultPresetRestoresToTheSameSuggestions) {
  const auto f = branin();
  Settings settings = default_settings();
  settings.seed = 42;
  settings.likelihood.refit_every = 2;  // so a restore also happens between two fits
  BayesianOptimizer bo(SearchSpace(f.lower, f.upper), settings, Eigen::Vector2d(1.0, 2.0));
  for (int i = 0; i < 9; ++i) {
    const Eigen::VectorXd x = bo.suggest();
    bo.observe(x, f.f(x));
  }
  expect_identical_continuation(bo, f, 4);  // saved right after an observation
  bo.suggest();
  expect_identical_continuation(bo, f, 3);  // saved with a pending suggestion
}

TEST(OptimizerState, PaperPresetRestoresToTheSameSuggestions) {
  const auto f = six_hump_camel();
  BayesianOptimizer bo(SearchSpace(f.lower, f.upper), paper_settings(), Eigen::Vector2d(0.5, 0.5));
  for (int i = 0; i < 6; ++i) {
    const Eigen::VectorXd x = bo.suggest();
    bo.observe(x, f.f(x));
  }
  expect_identical_continuation(bo, f, 4);
}

TEST(OptimizerState, SameSeedSameRunDifferentSeedDifferentRun) {
  const auto f = hartmann3();
  auto run = [&](std::uint64_t seed) {
    Settings settings = default_settings();
    settings.seed = seed;
    BayesianOptimizer bo(SearchSpace(f.lower, f.upper), settings);
    for (int i = 0; i < 8; ++i) {
      const Eigen::VectorXd x = bo.suggest();
      bo.observe(x, f.f(x));
    }
    return bo.suggest();
  };
  EXPECT_EQ(run(7), run(7));
  EXPECT_NE(run(7), run(8));
}

TEST(OptimizerState, SettingsRoundTripAndPartialOverride) {
  const Settings paper = paper_settings();
  EXPECT_EQ(settings_to_json(settings_from_json(settings_to_json(paper))), settings_to_json(paper));
  const Settings defaults = default_settings();
  EXPECT_EQ(settings_to_json(settings_from_json(settings_to_json(defaults))), settings_to_json(defaults));
  const Settings other = settings_from_json(nlohmann::json::parse(
      R"({"mean": "data_mean", "output_warping": "none", "likelihood": {"length_scale_prior_sigma": 0.5}})"));
  EXPECT_EQ(other.mean, MeanType::data_mean);
  EXPECT_EQ(other.output_warping, OutputWarping::none);
  EXPECT_EQ(other.likelihood.length_scale_prior_sigma, 0.5);
  EXPECT_EQ(other.likelihood.length_scale_prior_median, defaults.likelihood.length_scale_prior_median);
  const Settings s = settings_from_json(nlohmann::json::parse(R"({"preset": "paper", "data_driven": {"factor": 3.0}})"));
  EXPECT_EQ(s.data_driven.factor, 3.0);
  EXPECT_EQ(s.search, AcquisitionSearch::grid);
}
