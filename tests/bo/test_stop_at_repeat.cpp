// The repeat stop (stopping_criteria.hpp): once the acquisition's optimum lands on a trial
// already run, at the caller's resolution, the default preset says so before that trial runs,
// names the trial, keeps saying it through a saved state, and forgets it at the next
// observation; the paper preset, and the switch turned off, never say it.
#include "wbtune/bo/bayesian_optimizer.hpp"

#include <gtest/gtest.h>

#include <optional>
#include <string>

using namespace wbtune::bo;

namespace {

double bowl(const Eigen::VectorXd& x) { return (x.array() - 0.3).square().sum(); }

struct RepeatStop {
  std::string reason;
  Eigen::VectorXd suggestion;
};

// Suggest and observe the bowl until stop_before_running speaks or `budget` trials ran.
std::optional<RepeatStop> run_until_repeat(BayesianOptimizer& bo, int budget) {
  for (int i = 0; i < budget; ++i) {
    const Eigen::VectorXd x = bo.suggest();
    if (std::string reason = bo.stop_before_running(); !reason.empty()) return RepeatStop{reason, x};
    bo.observe(x, bowl(x));
  }
  return std::nullopt;
}

Settings coarse(Settings s) {
  s.resolution = {0.1, 0.1};  // unit-cube units: a trial within 0.05 on both axes is the same trial
  s.seed = 3;
  return s;
}

}  // namespace

TEST(StopAtRepeat, NamesTheTrialTheOptimumRepeatsBeforeRunningIt) {
  BayesianOptimizer bo(SearchSpace(Eigen::Vector2d::Zero(), Eigen::Vector2d::Ones()), coarse(default_settings()));
  const std::optional<RepeatStop> stop = run_until_repeat(bo, 40);
  ASSERT_TRUE(stop.has_value()) << "no repeat in 40 trials on a smooth bowl";
  const std::string prefix = "the acquisition's optimum repeats trial ";
  ASSERT_EQ(stop->reason.rfind(prefix, 0), 0u) << stop->reason;
  const int trial = std::stoi(stop->reason.substr(prefix.size()));
  ASSERT_GE(trial, 0);
  ASSERT_LT(trial, static_cast<int>(bo.evaluation_count()));
  // The repeated trial is one the model rates best: by then it lies in the bowl's bottom cell.
  EXPECT_LT(bowl(bo.observations()[static_cast<std::size_t>(trial)].x), 0.01);
  // The suggestion handed out instead (the most uncertain point) is not that trial's cell.
  const Eigen::VectorXd offset = (stop->suggestion - bo.observations()[static_cast<std::size_t>(trial)].x).cwiseAbs();
  EXPECT_FALSE((offset.array() < 0.05).all());

  EXPECT_EQ(BayesianOptimizer::from_state(bo.state()).stop_before_running(), stop->reason);
  EXPECT_TRUE(bo.stop_reason().empty()) << "the repeat stop speaks only before a trial";
  bo.observe(stop->suggestion, bowl(stop->suggestion));
  EXPECT_TRUE(bo.stop_before_running().empty());
}

TEST(StopAtRepeat, NeverInThePaperPresetNorWhenSwitchedOff) {
  Settings off = coarse(default_settings());
  off.stopping.stop_at_repeat = false;
  BayesianOptimizer without(SearchSpace(Eigen::Vector2d::Zero(), Eigen::Vector2d::Ones()), off);
  EXPECT_FALSE(run_until_repeat(without, 40).has_value());

  Settings paper = coarse(paper_settings());
  paper.stopping = {0.0, 0, 0, paper.stopping.stop_at_repeat};  // run on past its confidence stop
  EXPECT_FALSE(paper.stopping.stop_at_repeat);
  BayesianOptimizer grid(SearchSpace(Eigen::Vector2d::Zero(), Eigen::Vector2d::Ones()), paper, Eigen::Vector2d(0.5, 0.5));
  EXPECT_FALSE(run_until_repeat(grid, 25).has_value());
}
