// Save/restore: a restored optimiser must produce exactly the suggestions of the original,
// whether restored from the typed state (bo/optimizer_state.hpp) or from its JSON form
// (record/bo_state_json.hpp); a faulty state is refused naming the field.
#include "wbtune/bo/bayesian_optimizer.hpp"
#include "wbtune/bo/benchmark_functions.hpp"
#include "wbtune/record/bo_settings_json.hpp"
#include "wbtune/record/bo_state_json.hpp"

#include "../common/expect_error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

using namespace wbtune::bo;
using wbtune::record::bo_settings_from_json;
using wbtune::record::bo_state_from_json;
using wbtune::record::to_json;

namespace {

void expect_same_continuation(BayesianOptimizer original, BayesianOptimizer restored, const BenchmarkFunction& f,
                              int steps) {
  EXPECT_EQ(to_json(restored.state()).dump(), to_json(original.state()).dump());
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

void expect_identical_continuation(const BayesianOptimizer& original, const BenchmarkFunction& f, int steps) {
  // Round-trip through text, as a file on disk would.
  const std::string saved = to_json(original.state()).dump();
  expect_same_continuation(original, BayesianOptimizer::from_state(bo_state_from_json(nlohmann::json::parse(saved))), f,
                           steps);
  expect_same_continuation(original, BayesianOptimizer::from_state(original.state()), f, steps);
}

// Branin after 7 samples with a pending suggestion: every optional part of the state is set.
BayesianOptimizer started_branin() {
  const auto f = branin();
  Settings settings = default_settings();
  settings.seed = 5;
  settings.initial_points = 3;
  BayesianOptimizer bo(SearchSpace(f.lower, f.upper), settings, Eigen::Vector2d(1.0, 2.0));
  for (int i = 0; i < 7; ++i) {
    const Eigen::VectorXd x = bo.suggest();
    bo.observe(x, f.f(x), i == 2);
  }
  bo.suggest();
  return bo;
}

// The message from_state gives for the state of started_branin() after `change`.
std::string state_refusal(const std::function<void(BoState&)>& change) {
  BoState state = started_branin().state();
  change(state);
  return error_of([&] { BayesianOptimizer::from_state(state); });
}

// The message bo_state_from_json gives for the JSON form of started_branin() after `change`.
std::string json_refusal(const std::function<void(nlohmann::json&)>& change) {
  nlohmann::json j = to_json(started_branin().state());
  change(j);
  return error_of([&] { bo_state_from_json(j); });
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
  EXPECT_EQ(to_json(bo_settings_from_json(to_json(paper))), to_json(paper));
  const Settings defaults = default_settings();
  EXPECT_EQ(to_json(bo_settings_from_json(to_json(defaults))), to_json(defaults));
  const Settings other = bo_settings_from_json(nlohmann::json::parse(
      R"({"mean": "data_mean", "output_warping": "none", "likelihood": {"length_scale_prior_sigma": 0.5}})"));
  EXPECT_EQ(other.mean, MeanType::data_mean);
  EXPECT_EQ(other.output_warping, OutputWarping::none);
  EXPECT_EQ(other.likelihood.length_scale_prior_sigma, 0.5);
  EXPECT_EQ(other.likelihood.length_scale_prior_median, defaults.likelihood.length_scale_prior_median);
  const Settings s = bo_settings_from_json(nlohmann::json::parse(R"({"preset": "paper", "data_driven": {"factor": 3.0}})"));
  EXPECT_EQ(s.data_driven.factor, 3.0);
  EXPECT_EQ(s.search, AcquisitionSearch::grid);
}

TEST(OptimizerState, StateHoldsEverySampleAndSuggestion) {
  const BayesianOptimizer bo = started_branin();
  const BoState state = bo.state();
  ASSERT_EQ(state.samples.size(), 7u);
  EXPECT_TRUE(state.samples[2].failed);
  EXPECT_FALSE(state.samples[3].failed);
  EXPECT_EQ(state.samples[6].x, bo.observations()[6].x);
  EXPECT_EQ(state.design.size(), 4u);  // the default point and 3 Sobol points
  EXPECT_EQ(state.design[0], bo.space().to_unit(Eigen::Vector2d(1.0, 2.0)));
  ASSERT_TRUE(state.pending.has_value());
  ASSERT_TRUE(state.last_bo.has_value());
  EXPECT_EQ(*state.pending, state.last_bo->x);
  EXPECT_EQ(state.hyperparameters.length_scales, bo.model().kernel().length_scales());
  EXPECT_EQ(state.hyperparameters.jitter, bo.model().jitter());
}

TEST(OptimizerState, FromStateRefusesAFaultyStateNamingTheField) {
  EXPECT_EQ(state_refusal([](BoState& s) { s.default_point = Eigen::Vector3d::Zero(); }),
            "bo state: default_point has 3 entries; expected 2");
  EXPECT_EQ(state_refusal([](BoState& s) { s.design[1] = Eigen::VectorXd::Zero(1); }),
            "bo state: design row has 1 entries; expected 2");
  EXPECT_EQ(state_refusal([](BoState& s) { s.believed = 8; }), "bo state: samples.believed exceeds the number of samples");
  EXPECT_EQ(state_refusal([](BoState& s) { s.samples[4].x = Eigen::VectorXd::Zero(3); }),
            "bo state: samples.x row has 3 entries; expected 2");
  EXPECT_EQ(state_refusal([](BoState& s) { s.samples[4].y = std::numeric_limits<double>::quiet_NaN(); }),
            "bo state: a saved sample y is not finite");
  EXPECT_NE(state_refusal([](BoState& s) { s.samples[4].x[0] = 99.0; }).find("saved sample x"), std::string::npos);
  EXPECT_EQ(state_refusal([](BoState& s) { s.pending = Eigen::VectorXd::Zero(1); }),
            "bo state: pending has 1 entries; expected 2");
  EXPECT_EQ(state_refusal([](BoState& s) { s.last_bo->x = Eigen::Vector3d::Zero(); }),
            "bo state: last_bo.x has 3 entries; expected 2");
  EXPECT_EQ(state_refusal([](BoState& s) { s.random_state = "garbage"; }),
            "bo: random state string is not a valid mt19937_64 state");
  EXPECT_NE(state_refusal([](BoState& s) { s.settings.initial_points = -1; }).find("initial_points"), std::string::npos);
  EXPECT_EQ(state_refusal([](BoState&) {}), "");  // the unchanged state is accepted
}

TEST(OptimizerState, JsonFormRefusalsKeepTheirWording) {
  EXPECT_EQ(json_refusal([](nlohmann::json& j) { j = nlohmann::json::array(); }),
            "bo state: not a wbtune.bo.optimizer JSON object");
  EXPECT_EQ(json_refusal([](nlohmann::json& j) { j["format"] = "other"; }), "bo state: not a wbtune.bo.optimizer JSON object");
  EXPECT_EQ(json_refusal([](nlohmann::json& j) { j["version"] = 2; }), "bo state: unsupported version (expected 1)");
  EXPECT_EQ(json_refusal([](nlohmann::json& j) { j["samples"]["y"].erase(0); }),
            "bo state: samples.x and samples.y differ in length");
  EXPECT_EQ(json_refusal([](nlohmann::json& j) { j["samples"]["failed"].erase(0); }),
            "bo state: samples.failed and samples.y differ in length");
  EXPECT_EQ(json_refusal([](nlohmann::json& j) { j["last_bo"].erase("kappa"); }),
            "bo state: malformed JSON ([json.exception.out_of_range.403] key 'kappa' not found)");
  EXPECT_EQ(json_refusal([](nlohmann::json& j) { j["samples_at_last_fit"] = "x"; }).rfind("bo state: malformed JSON (", 0), 0u);
  EXPECT_EQ(json_refusal([](nlohmann::json& j) { j["settings"]["grid_step"] = 20; }),
            "bo settings: unknown key 'grid_step' in settings");
  EXPECT_EQ(json_refusal([](nlohmann::json&) {}), "");
}

TEST(OptimizerState, OlderStatesWithoutFailureFlagsLiesJitterOrPendingRepeatsAreRead) {
  const auto f = branin();
  Settings settings = default_settings();
  settings.seed = 8;
  BayesianOptimizer original(SearchSpace(f.lower, f.upper), settings);
  for (int i = 0; i < 7; ++i) {
    const Eigen::VectorXd x = original.suggest();
    original.observe(x, f.f(x));
  }
  nlohmann::json j = to_json(original.state());
  j["samples"].erase("failed");
  j["samples"].erase("believed");
  j["hyperparameters"].erase("jitter");
  j.erase("pending_repeats");
  const BoState state = bo_state_from_json(j);
  for (const Observation& o : state.samples) EXPECT_FALSE(o.failed);
  EXPECT_EQ(state.believed, 0u);
  expect_same_continuation(original, BayesianOptimizer::from_state(state), f, 2);
}

TEST(OptimizerState, JsonFormRoundTripsByteForByte) {
  const nlohmann::json j = to_json(started_branin().state());
  EXPECT_EQ(to_json(bo_state_from_json(nlohmann::json::parse(j.dump(1)))).dump(1), j.dump(1));
  // The keys of the saved form (pending_repeats since the repeat stop; older states lack it).
  std::vector<std::string> keys;
  for (const auto& [key, value] : j.items()) keys.push_back(key);
  EXPECT_EQ(keys, (std::vector<std::string>{"default_point", "design", "format", "hyperparameters", "last_bo", "lower",
                                            "pending", "pending_repeats", "random_state", "samples", "samples_at_last_fit",
                                            "settings", "upper", "version"}));
}
