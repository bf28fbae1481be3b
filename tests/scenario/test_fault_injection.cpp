// Faults forced into one trial of a real optimisation run (scenario/fault_injection.hpp): each
// ends that trial as failed, with its reason in trials.jsonl and a large finite cost; the trials
// before it are untouched and the run goes on with trials that the fault does not reach.
#include "../common/expect_error.hpp"
#include "scenario_test_support.hpp"
#include "wbtune/optim/task_optimization.hpp"
#include "wbtune/scenario/fault_injection.hpp"
#include "wbtune/scenario/scenario_loader.hpp"
#include "wbtune/scenario/trial_runner.hpp"

#include <gmock/gmock.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>

namespace wbtune::scenario {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;
using namespace wbtune::scenario::testing;

std::vector<nlohmann::json> read_log(const std::string& dir) {
  std::ifstream in(dir + "/trials.jsonl");
  std::vector<nlohmann::json> trials;
  for (std::string line; std::getline(in, line);) trials.push_back(nlohmann::json::parse(line));
  return trials;
}

nlohmann::json without_clock(nlohmann::json j) {
  j.erase("rollout_wall_s");
  j.erase("bo_update_s");
  return j;
}

const TrialRunner& obstacle() {
  static const TrialRunner r(load_scenario(std::string(WBTUNE_SOURCE_DIR) + "/scenarios/obstacle_avoidance.yaml"));
  return r;
}

// The only shipped floating-base scenario (the one robot that can fall), cut to 3 s trials:
// the shove comes at 0.5 s, and the sanitizer build runs these trials about 8 times slower.
const TrialRunner& heavy_weight() {
  static const TrialRunner r([] {
    Scenario s = load_scenario(std::string(WBTUNE_SOURCE_DIR) + "/scenarios/heavy_weight.yaml");
    s.termination.time_limit = 3.0;
    return s;
  }());
  return r;
}

std::vector<nlohmann::json> optimize(const TrialRunner& runner, const std::string& name, int max_trials,
                                     const std::function<FaultInjection(int)>& fault = {}) {
  optim::TaskOptimizationOptions options;
  options.out_dir = temp_dir(name);
  options.max_trials = max_trials;
  options.inject_fault = fault;
  optim::optimize_task(runner, options);
  return read_log(options.out_dir);
}

// The obstacle run with the paper preset: trial 2 (z' = 0.25 m, t' = 0.25 s) reaches the goal
// at about 0.3 s when nothing goes wrong; the faults strike it at 0.1 s.
constexpr int kFaultyTrial = 2;
constexpr double kFaultTime = 0.1;
constexpr int kMaxTrials = 3;

// Runs the obstacle scenario with `kind` in trial kFaultyTrial, and without it, and checks what
// every fault must give; returns that trial's record for the fault's own checks. (Each test
// has its own directories: ctest runs them in parallel processes.)
nlohmann::json run_with_fault(FaultKind kind) {
  const std::vector<nlohmann::json> clean = optimize(obstacle(), "fault_free_" + to_string(kind), kMaxTrials);
  EXPECT_GT(clean.size(), static_cast<std::size_t>(kFaultyTrial));
  EXPECT_TRUE(clean[kFaultyTrial]["success"].get<bool>()) << "the trial chosen for the fault must succeed without it";

  const std::vector<nlohmann::json> log = optimize(obstacle(), "fault_" + to_string(kind), kMaxTrials, [&](int trial) {
    return trial == kFaultyTrial ? FaultInjection{kind, kFaultTime} : FaultInjection{};
  });
  EXPECT_GT(log.size(), static_cast<std::size_t>(kFaultyTrial + 1)) << "the run stopped at the faulty trial";
  if (log.size() <= static_cast<std::size_t>(kFaultyTrial)) return {};
  for (int i = 0; i < kFaultyTrial; ++i) EXPECT_EQ(without_clock(log[i]), without_clock(clean[i])) << "trial " << i;

  const nlohmann::json& faulty = log[kFaultyTrial];
  EXPECT_EQ(faulty["omega"], clean[kFaultyTrial]["omega"]);
  EXPECT_FALSE(faulty["success"].get<bool>());
  EXPECT_TRUE(faulty["failure"].is_string()) << faulty.dump();
  // A large finite cost: at least the scenario's failure cost, every component a number.
  const double failure_cost = obstacle().scenario().termination.failure_cost;
  for (const char* field : {"tracking", "goal", "energy", "j_T", "j_T_normalised", "objective"}) {
    EXPECT_TRUE(faulty["cost"][field].is_number() && std::isfinite(faulty["cost"][field].get<double>()))
        << field << " in " << faulty.dump();
  }
  if (faulty["cost"]["objective"].is_number()) {
    EXPECT_GE(faulty["cost"]["objective"].get<double>(), failure_cost);
  }

  // The next trial ran as it would have without any fault: the fault stayed in its trial.
  const nlohmann::json& next = log[kFaultyTrial + 1];
  const std::vector<double> omega = next["omega"].get<std::vector<double>>();
  const TrialOutcome rerun =
      obstacle().run(Eigen::Map<const Eigen::VectorXd>(omega.data(), static_cast<Eigen::Index>(omega.size())));
  EXPECT_EQ(next["success"].get<bool>(), rerun.success);
  EXPECT_EQ(next["goal_error_m"].get<double>(), rerun.goal_error);
  EXPECT_EQ(next["failure"].is_null(), rerun.failure.empty());
  return faulty;
}

TEST(FaultInjection, NanStateEndsTheTrialWhenItAppears) {
  const nlohmann::json trial = run_with_fault(FaultKind::NonFiniteState);
  ASSERT_TRUE(trial["failure"].is_string());
  EXPECT_THAT(trial["failure"].get<std::string>(), StartsWith("non_finite_state: robot state is not finite"));
  EXPECT_NEAR(trial["sim_s"].get<double>(), kFaultTime, 0.011);
  EXPECT_FALSE(trial["fell"].get<bool>());
}

TEST(FaultInjection, InfeasibleQpFailsTheTrialAndSaysWhen) {
  const nlohmann::json trial = run_with_fault(FaultKind::InfeasibleQp);
  ASSERT_TRUE(trial["failure"].is_string());
  const std::string failure = trial["failure"].get<std::string>();
  EXPECT_THAT(failure, StartsWith("qp_failure: the controller could not solve its full QP"));
  EXPECT_THAT(failure, HasSubstr("QP Infeasible"));
  EXPECT_THAT(failure, HasSubstr("first at t = 0.1"));
  EXPECT_GT(trial["degraded_control_steps"].get<int>(), 0);
}

TEST(FaultInjection, MujocoBadQaccEndsTheTrialWithMujocosWarning) {
  const nlohmann::json trial = run_with_fault(FaultKind::UnstableSimulation);
  ASSERT_TRUE(trial["failure"].is_string());
  const std::string failure = trial["failure"].get<std::string>();
  EXPECT_THAT(failure, StartsWith("mujoco_warning: MuJoCo warning " + std::to_string(mjWARN_BADQACC)));
  EXPECT_THAT(failure, HasSubstr("huge value in QACC"));
  EXPECT_NEAR(trial["sim_s"].get<double>(), kFaultTime, 0.011);
}

TEST(FaultInjection, FallEndsTheTrialAsFallen) {
  const std::vector<nlohmann::json> log =
      optimize(heavy_weight(), "fault_fall", 2, [](int trial) { return trial == 1 ? FaultInjection{FaultKind::Fall, 0.5} : FaultInjection{}; });
  ASSERT_GE(log.size(), 3u) << "the run stopped at the fallen trial";
  const nlohmann::json& fallen = log[1];
  EXPECT_FALSE(fallen["success"].get<bool>());
  EXPECT_TRUE(fallen["fell"].get<bool>());
  ASSERT_TRUE(fallen["failure"].is_string());
  EXPECT_THAT(fallen["failure"].get<std::string>(), StartsWith("fallen: root"));
  EXPECT_GE(fallen["cost"]["objective"].get<double>(), heavy_weight().scenario().termination.failure_cost);
  EXPECT_TRUE(std::isfinite(fallen["cost"]["objective"].get<double>()));
  // Twice its weight sideways topples the robot within a second of the shove ...
  EXPECT_LT(fallen["sim_s"].get<double>(), 1.5);
  // ... while unpushed, at the same omega, it stands to the end (the fault made the fall).
  const auto at = [](const nlohmann::json& trial) {
    const std::vector<double> omega = trial["omega"].get<std::vector<double>>();
    return Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(omega.data(), static_cast<Eigen::Index>(omega.size())));
  };
  const TrialOutcome unpushed = heavy_weight().run(at(fallen));
  EXPECT_FALSE(unpushed.fell) << unpushed.failure;
  EXPECT_NEAR(unpushed.sim_time, 3.0, 0.02);
  // Trial 2 ran, and without the fault: a fresh run at its omega gives the same outcome.
  const TrialOutcome rerun = heavy_weight().run(at(log[2]));
  EXPECT_EQ(log[2]["goal_error_m"].get<double>(), rerun.goal_error);
  EXPECT_EQ(log[2]["fell"].get<bool>(), rerun.fell);
}

TEST(FaultInjection, ImpossibleFaultsAreErrors) {
  expect_error_mentioning([] { run_with_fault(obstacle(), obstacle().default_omega(), {}, {FaultKind::Fall, 0.1}); },
                          {"fall", "floating-base"});
  expect_error_mentioning([] { run_with_fault(obstacle(), obstacle().default_omega(), {}, {FaultKind::NonFiniteState, -1.0}); },
                          {"fault injection", "-1"});
}

}  // namespace
}  // namespace wbtune::scenario
