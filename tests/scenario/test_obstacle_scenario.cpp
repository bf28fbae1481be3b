// The obstacle scenario against its physical outcome: the plate, and nothing else, is what
// makes the nominal trial fail; an omega that moves the hand early gets past it; Algorithm 1
// finds such an omega in a handful of trials; the same omega always gives the same trial; the
// twelve-variable obstacle course's default run stops by itself soon after its first success.
#include "scenario_test_support.hpp"
#include "wbtune/optim/task_optimization.hpp"
#include "wbtune/scenario/scenario_loader.hpp"
#include "wbtune/scenario/trial_runner.hpp"

#include <gmock/gmock.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

namespace wbtune::scenario {
namespace {

using namespace wbtune::scenario::testing;

std::string shipped() { return std::string(WBTUNE_SOURCE_DIR) + "/scenarios/obstacle_avoidance.yaml"; }

// Highest z of the task point over a trial's series CSV (column act_z), relative to its start.
double max_rise(const std::string& csv) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  double start = 0, highest = -1e9;
  bool first = true;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string cell;
    for (int column = 0; column <= 6; ++column) std::getline(row, cell, ',');
    const double z = std::stod(cell);
    if (first) start = z;
    first = false;
    highest = std::max(highest, z);
  }
  return highest - start;
}

TEST(ObstacleScenario, NominalTrialIsBlockedBelowThePlate) {
  const TrialRunner runner(load_scenario(shipped()));
  const std::string csv = temp_dir("nominal") + ".csv";
  TrialLogFiles logs;
  logs.series_csv = csv;
  const TrialOutcome nominal = runner.run(runner.default_omega(), logs);
  EXPECT_FALSE(nominal.success);
  EXPECT_TRUE(nominal.failure.empty()) << nominal.failure;
  EXPECT_GT(nominal.goal_error, 0.1);
  // The plate's underside is 11.5 cm above the start and the hand is 4 cm tall above the point:
  // the point stays below 11.5 cm.
  EXPECT_LT(max_rise(csv), 0.115);
  EXPECT_NEAR(nominal.sim_time, 10.0, 0.02);  // ran to the time limit
}

TEST(ObstacleScenario, WithoutThePlateTheNominalTrialSucceeds) {
  const std::string yaml = edited(obstacle_yaml(), "disturbances:\n  - type: obstacle\n    body: obstacle\n    time: 1.0\n",
                                  "disturbances:\n  - type: obstacle\n    body: obstacle\n    time: 100.0\n");
  const TrialRunner runner(load_scenario(write_temp("no_plate.yaml", yaml)));
  const TrialOutcome nominal = runner.run(runner.default_omega());
  EXPECT_TRUE(nominal.success);
  EXPECT_LE(nominal.goal_error, 0.03);
  EXPECT_LT(nominal.sim_time, 2.6);
}

TEST(ObstacleScenario, EarlyHighWaypointPassesThePlate) {
  const TrialRunner runner(load_scenario(shipped()));
  const TrialOutcome early = runner.run(Eigen::Vector2d(0.25, 0.3));
  EXPECT_TRUE(early.success) << "goal error " << early.goal_error;
  EXPECT_EQ(early.degraded_steps, 0);
}

TEST(ObstacleScenario, SameOmegaGivesTheSameTrial) {
  const TrialRunner runner(load_scenario(shipped()));
  const TrialOutcome a = runner.run(Eigen::Vector2d(0.2, 0.8));
  const TrialOutcome b = runner.run(Eigen::Vector2d(0.2, 0.8));
  EXPECT_EQ(a.sums.steps, b.sums.steps);
  EXPECT_EQ(a.sums.tracking, b.sums.tracking);
  EXPECT_EQ(a.sums.energy, b.sums.energy);
  EXPECT_EQ(a.goal_error, b.goal_error);
}

TEST(ObstacleScenario, GoalReachedFromTheStartEndsAfterOneControlPeriod) {
  const std::string yaml = edited(obstacle_yaml(), "  goal_tolerance: 0.03\n", "  goal_tolerance: 0.5\n");
  const TrialRunner runner(load_scenario(write_temp("goal_at_start.yaml", yaml)));
  optim::TaskOptimizationOptions options;
  options.out_dir = temp_dir("goal_at_start");
  const record::RunSummary summary = optim::optimize_task(runner, options);
  EXPECT_TRUE(summary.nominal.success);
  EXPECT_EQ(summary.trials, 1);
  EXPECT_NEAR(summary.sim_s, runner.scenario().control_period, 1e-9);
}

TEST(ObstacleScenario, OmegaOutsideTheBoundsIsRejected) {
  const TrialRunner runner(load_scenario(shipped()));
  EXPECT_THROW(runner.run(Eigen::Vector2d(0.3, 1.0)), Error);
  EXPECT_THROW(runner.run(Eigen::Vector3d(0.1, 1.0, 1.0)), Error);
}

// The course's twelve variables: the default preset's learned noise keeps its confidence below
// 99 %, and before the repeat stop the run spent all 30 trials, the last ones at box corners,
// after its first success at trial 6. Measured now: the acquisition's optimum repeats trial 10
// when trial 13 is asked for, so the run ends after trial 12.
TEST(ObstacleScenario, CourseStopsByItselfSoonAfterItsFirstSuccess) {
  const TrialRunner runner(load_scenario(std::string(WBTUNE_SOURCE_DIR) + "/scenarios/obstacle_course.yaml"));
  optim::TaskOptimizationOptions options;
  options.out_dir = temp_dir("optimize_course");
  const record::RunSummary summary = optim::optimize_task(runner, options);
  ASSERT_TRUE(summary.trials_to_success.has_value());
  ASSERT_TRUE(summary.optimisation.has_value());
  EXPECT_THAT(summary.optimisation->stop_reason, ::testing::HasSubstr("the acquisition's optimum repeats trial"));
  EXPECT_TRUE(summary.converged);
  EXPECT_TRUE(summary.optimized.success);
  const int last_trial = summary.trials - 1;
  EXPECT_LE(last_trial - *summary.trials_to_success, 6);
  EXPECT_LT(last_trial, 30);
  // The confidence reported is that of the last trial run (98.5 %), not of the suggestion
  // that was stopped (the most uncertain point, about 0 %).
  EXPECT_GT(summary.confidence.value_or(0.0), 90.0);
}

TEST(ObstacleScenario, PaperAlgorithmSucceedsWithinSevenTrialsAndLogsEveryTrial) {
  const TrialRunner runner(load_scenario(shipped()));
  optim::TaskOptimizationOptions options;
  options.out_dir = temp_dir("optimize_paper");
  const record::RunSummary summary = optim::optimize_task(runner, options);
  EXPECT_FALSE(summary.nominal.success);
  EXPECT_TRUE(summary.optimized.success);
  ASSERT_TRUE(summary.trials_to_success.has_value());
  EXPECT_LE(*summary.trials_to_success, 7);
  EXPECT_TRUE(summary.converged);
  EXPECT_GE(summary.confidence.value(), 99.0);
  // One flushed line per trial, the nominal one first.
  std::ifstream log(options.out_dir + "/trials.jsonl");
  std::string line;
  int lines = 0;
  while (std::getline(log, line)) {
    const nlohmann::json trial = nlohmann::json::parse(line);
    EXPECT_EQ(trial["trial"].get<int>(), lines);
    ++lines;
  }
  EXPECT_EQ(lines, summary.trials + (summary.optimized.trial >= summary.trials));
  EXPECT_TRUE(std::filesystem::exists(options.out_dir + "/surrogate.json"));
  EXPECT_TRUE(std::filesystem::exists(options.out_dir + "/trial_0000_qpos.csv"));
  // The goal, for plots: 25 cm above the reference's start (first row of the nominal series).
  std::ifstream series(options.out_dir + "/trial_0000.csv");
  std::getline(series, line);  // header: t, ref_x, ref_y, ref_z, ...
  std::getline(series, line);
  std::stringstream row(line);
  std::vector<double> first;
  for (std::string cell; std::getline(row, cell, ',') && first.size() < 4;) first.push_back(std::stod(cell));
  ASSERT_EQ(first.size(), 4u);
  ASSERT_TRUE(summary.goal.has_value());
  EXPECT_NEAR((*summary.goal)[0], first[1], 1e-4);
  EXPECT_NEAR((*summary.goal)[1], first[2], 1e-4);
  EXPECT_NEAR((*summary.goal)[2], first[3] + 0.25, 1e-4);
}

}  // namespace
}  // namespace wbtune::scenario
