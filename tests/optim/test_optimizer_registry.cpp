// The optimiser registry (optim/optimizer_registry.hpp): every kind builds and says its name,
// the name list below optim (common/optimizer_kinds.hpp, what the scenario loader checks) is
// the registry's, the command line's list is the registry's, and the benchmark's list is the
// registry's kinds without the aliases.
#include "wbtune/common/optimizer_kinds.hpp"
#include "wbtune/evaluation/benchmark_run.hpp"
#include "wbtune/optim/optimizer_registry.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace wbtune::optim {
namespace {

OptimizerRequest request(const std::string& kind) {
  OptimizerRequest r;
  r.kind = kind;
  r.preset = "paper";
  r.lower = Eigen::Vector2d(0.0, 0.25);
  r.upper = Eigen::Vector2d(0.25, 2.4);
  r.grid_steps = Eigen::Vector2d(0.03, 0.125);
  r.default_point = Eigen::Vector2d(0.125, 1.25);
  r.seed = 5;
  return r;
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
    const Eigen::VectorXd x = built->suggest();
    EXPECT_EQ(x.size(), 2) << kind.name;
    EXPECT_EQ(find_optimizer_kind(kind.name), &kind);
  }
  EXPECT_EQ(find_optimizer_kind("simplex"), nullptr);
}

TEST(OptimizerRegistry, TheNameListOfTheLoaderAndTheCommandLineIsTheRegistrys) {
  EXPECT_EQ(optimizer_kind_names(), wbtune::optimizer_kinds());
  EXPECT_EQ(optimizer_kinds(), wbtune::optimizer_kinds());
  const std::string help = optimizer_kinds_help();
  for (const OptimizerKind& kind : optimizer_registry()) EXPECT_NE(help.find(kind.name), std::string::npos) << kind.name;
}

TEST(OptimizerRegistry, TheBenchmarkRunsEveryKindButTheAliases) {
  std::vector<std::string> expected;
  for (const OptimizerKind& kind : optimizer_registry())
    if (!kind.alias) expected.push_back(kind.name);
  EXPECT_EQ(evaluation::benchmark_optimizers(), expected);
  EXPECT_EQ(non_alias_kind_names(), expected);
  const std::vector<std::string>& names = evaluation::benchmark_optimizers();
  EXPECT_NE(std::find(names.begin(), names.end(), "bo"), names.end());
  EXPECT_EQ(std::find(names.begin(), names.end(), "bo-default"), names.end());  // the benchmark's bo
  EXPECT_TRUE(find_optimizer_kind("bo-default")->alias);
}

}  // namespace
}  // namespace wbtune::optim
