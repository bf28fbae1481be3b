// A stop request (Ctrl-C, SIGTERM, SIGHUP; common/stop_request.hpp) is honoured within one
// control period by a trial and within one block of grid points by the BO's grid search, and an
// optimisation stopped between trials writes the summary of what finished.
#include "scenario_test_support.hpp"
#include "wbtune/bo/acquisition.hpp"
#include "wbtune/bo/acquisition_search.hpp"
#include "wbtune/bo/gaussian_process.hpp"
#include "wbtune/common/stop_request.hpp"
#include "wbtune/optim/task_optimization.hpp"
#include "wbtune/scenario/scenario_loader.hpp"
#include "wbtune/scenario/trial_runner.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>

namespace wbtune::scenario {
namespace {

// Clears the process-wide request whatever the test does, so later tests run normally.
struct StopRequestGuard {
  StopRequestGuard() { clear_stop_request(); }
  ~StopRequestGuard() { clear_stop_request(); }
};

TEST(StopRequest, ATrialEndsWithinOneControlPeriodAndIsNoResult) {
  const StopRequestGuard guard;
  const TrialRunner runner(load_scenario(std::string(WBTUNE_SOURCE_DIR) + "/scenarios/obstacle_avoidance.yaml"));
  const TrialOutcome normal = runner.run(runner.default_omega());
  ASSERT_FALSE(normal.interrupted);
  ASSERT_GT(normal.sim_time, 5.0);  // the blocked nominal trial runs to its 10 s limit

  request_stop();
  const TrialOutcome stopped = runner.run(runner.default_omega());
  EXPECT_TRUE(stopped.interrupted);
  EXPECT_FALSE(stopped.success);
  EXPECT_LE(stopped.sim_time, runner.scenario().control_period + 1e-12);
}

TEST(StopRequest, TheGridSearchStopsAtItsNextBlockOfPoints) {
  const StopRequestGuard guard;
  bo::GaussianProcess gp(2, bo::Kernel(bo::KernelType::squared_exponential, Eigen::Vector2d(0.3, 0.3), 1.0), 0.0, 0.0, 1e-10);
  gp.add_sample(Eigen::Vector2d(0.2, 0.7), 1.0);
  gp.add_sample(Eigen::Vector2d(0.8, 0.1), 0.5);
  const bo::Acquisition acquisition(bo::AcquisitionSettings{}, 1, 2, 0.0);
  const bo::Grid grid({301, 301});
  EXPECT_NO_THROW((void)bo::minimize_on_grid(gp, acquisition, grid));
  request_stop();
  EXPECT_THROW((void)bo::minimize_on_grid(gp, acquisition, grid), Interrupted);
}

// Stopped between trials (here by the on_trial callback after trial 1, as a signal handler
// would): the summary holds the finished trials, says it was interrupted and how to go on.
TEST(StopRequest, AnOptimisationStoppedBetweenTrialsSummarisesWhatFinished) {
  const StopRequestGuard guard;
  const TrialRunner runner(load_scenario(std::string(WBTUNE_SOURCE_DIR) + "/scenarios/obstacle_avoidance.yaml"));
  const std::filesystem::path out = std::filesystem::temp_directory_path() / ("wbtune_stop_request_" + std::to_string(::getpid()));
  std::filesystem::remove_all(out);
  optim::TaskOptimizationOptions options;
  options.out_dir = out.string();
  options.on_trial = [](const record::TrialRecord& trial) {
    if (trial.trial == 1) request_stop();
  };
  const record::RunSummary summary = optim::optimize_task(runner, options);
  ASSERT_TRUE(summary.optimisation.has_value());
  EXPECT_TRUE(summary.optimisation->interrupted);
  EXPECT_EQ(summary.trials, 2);
  EXPECT_NE(summary.optimisation->stop_reason.find("after trial 1"), std::string::npos);
  EXPECT_NE(summary.optimisation->stop_reason.find("--resume"), std::string::npos);
  EXPECT_FALSE(summary.optimisation->recommended.has_value());
  std::filesystem::remove_all(out);
}

}  // namespace
}  // namespace wbtune::scenario
