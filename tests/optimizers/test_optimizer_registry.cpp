// The optimiser registry (optimizers/optimizer_registry.hpp): every kind builds and says its
// name, a choice is identified once (kind, preset, the kind's own settings block) with errors
// that name the part at fault, and the name lists of the command line and the benchmark are
// the registry's.
#include "../common/expect_error.hpp"
#include "wbtune/evaluation/benchmark_run.hpp"
#include "wbtune/optimizers/optimizer_registry.hpp"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <algorithm>

namespace wbtune::optimizers {
namespace {

OptimizerRequest request(const std::string& name) {
  OptimizerRequest r;
  r.identity = identify_optimizer({name, std::nullopt, "{}"});
  r.lower = Eigen::Vector2d(0.0, 0.25);
  r.upper = Eigen::Vector2d(0.25, 2.4);
  r.grid_steps = Eigen::Vector2d(0.03, 0.125);
  r.default_point = Eigen::Vector2d(0.125, 1.25);
  r.seed = 5;
  return r;
}

using Part = OptimizerChoiceError::Part;

// The part a choice is refused for, and its message.
std::pair<Part, std::string> refusal(const OptimizerChoice& choice) {
  try {
    (void)identify_optimizer(choice);
  } catch (const OptimizerChoiceError& e) {
    return {e.part(), e.what()};
  }
  ADD_FAILURE() << "accepted: " << choice.name;
  return {Part::name, ""};
}

TEST(OptimizerRegistry, EveryKindBuildsThroughItsFactoryAndThroughMakeOptimizer) {
  ASSERT_FALSE(optimizer_registry().empty());
  for (const OptimizerKind& kind : optimizer_registry()) {
    EXPECT_FALSE(kind.description.empty()) << kind.name;
    EXPECT_EQ(kind.description.find('\n'), std::string::npos) << kind.name;
    ASSERT_TRUE(kind.make) << kind.name;
    const std::unique_ptr<Optimizer> built = kind.make(request(kind.name));
    ASSERT_NE(built, nullptr) << kind.name;
    EXPECT_EQ(make_optimizer(request(kind.name))->name(), built->name()) << kind.name;
    EXPECT_EQ(built->name(), request(kind.name).identity.name()) << kind.name;
    EXPECT_EQ(built->suggest().size(), 2) << kind.name;
    EXPECT_EQ(find_optimizer_kind(kind.name), &kind);
  }
  EXPECT_EQ(find_optimizer_kind("simplex"), nullptr);
  EXPECT_EQ(find_optimizer_kind("bo-paper"), nullptr);  // a name, not a kind
}

TEST(OptimizerRegistry, ANameFixesItsPresetAndAKindAloneTakesTheAskedOrItsDefault) {
  EXPECT_EQ(identify_optimizer({"bo", std::nullopt, "{}"}), (OptimizerIdentity{"bo", "default", "{}"}));
  EXPECT_EQ(identify_optimizer({"bo", "paper", "{}"}).name(), "bo-paper");
  EXPECT_EQ(identify_optimizer({"bo-paper", "default", "{}"}).name(), "bo-paper");
  EXPECT_EQ(identify_optimizer({"bo-default", "paper", "{}"}).name(), "bo-default");
  // A kind without presets ignores a scenario's preset, but not an unknown one.
  EXPECT_EQ(identify_optimizer({"cmaes", "paper", "{}"}), (OptimizerIdentity{"cmaes", "", "{}"}));
  EXPECT_EQ(refusal({"cmaes", "bogus", "{}"}).first, Part::preset);
  const auto [part, message] = refusal({"cmaes2", std::nullopt, "{}"});
  EXPECT_EQ(part, Part::name);
  for (const char* name : {"'cmaes2'", "bo-paper", "cmaes", "direct-l"}) EXPECT_NE(message.find(name), std::string::npos) << message;
}

TEST(OptimizerRegistry, TheKindsOwnSettingsBlockIsKeptAndCheckedAndTheOthersAreChecked) {
  const std::string settings = R"({"bo": {"initial_points": 3}})";
  EXPECT_EQ(identify_optimizer({"bo", std::nullopt, settings}).settings, R"({"initial_points":3})");
  EXPECT_EQ(identify_optimizer({"random", std::nullopt, settings}).settings, "{}");
  const auto [part, message] = refusal({"random", std::nullopt, R"({"bo": {"initial_pointz": 3}})"});
  EXPECT_EQ(part, Part::settings);
  EXPECT_NE(message.find("initial_pointz"), std::string::npos) << message;
}

TEST(OptimizerRegistry, ASettingsPatchMergesIntoItsKindsBlockAndIsChecked) {
  const OptimizerChoice patched = with_settings_patch({"bo", std::nullopt, R"({"bo": {"initial_points": 3}})"}, "bo",
                                                      R"({"stopping": {"max_iterations": 7}})");
  EXPECT_EQ(nlohmann::json::parse(patched.settings),
            nlohmann::json::parse(R"({"bo": {"initial_points": 3, "stopping": {"max_iterations": 7}}})"));
  EXPECT_THROW(with_settings_patch({}, "bo", R"({"nonsense": 1})"), OptimizerChoiceError);
  EXPECT_THROW(with_settings_patch({}, "cmaes", "{}"), OptimizerChoiceError);
}

TEST(OptimizerRegistry, TheCommandLinesNamesAndTheBenchmarksAreTheRegistrys) {
  const std::vector<std::string> names = optimizer_names();
  const std::string help = optimizer_names_help();
  for (const std::string& name : names) {
    EXPECT_NO_THROW(identify_optimizer({name, std::nullopt, "{}"})) << name;
    EXPECT_NE(help.find(name), std::string::npos) << name;
  }
  // The benchmark runs each identity once: bo (its default preset), bo-paper, then the others.
  const std::vector<std::string>& benchmark = evaluation::benchmark_optimizers();
  EXPECT_EQ(benchmark, distinct_optimizer_names());
  EXPECT_EQ(std::vector<std::string>(benchmark.begin(), benchmark.begin() + 4),
            (std::vector<std::string>{"bo", "bo-paper", "cmaes", "random"}));
  EXPECT_EQ(std::find(benchmark.begin(), benchmark.end(), "bo-default"), benchmark.end());
  EXPECT_EQ(preset_names(), (std::vector<std::string>{"default", "paper"}));
}

}  // namespace
}  // namespace wbtune::optimizers
