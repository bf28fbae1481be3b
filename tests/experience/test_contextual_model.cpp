// The contextual model and the warm start it gives (experience/contextual_model.hpp,
// warm_start_optimizer.hpp), on a problem whose answer is known: omega succeeds in context c
// when |omega - c| < 0.1, its goal error growing with the distance, so the best omega follows c.
// Then the real thing: a second optimize run on the obstacle scenario, warm-started from the
// first run's store, succeeds at its first optimisation trial; another scenario's store is refused.
#include "../common/expect_error.hpp"
#include "wbtune/experience/warm_start_optimizer.hpp"
#include "wbtune/optim/experience_link.hpp"
#include "wbtune/optim/task_optimization.hpp"
#include "wbtune/scenario/scenario_loader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <unistd.h>

namespace wbtune::experience {
namespace {

constexpr double kTolerance = 0.03;

ContextualSample sample_at(double omega, double context) {
  const double distance = std::abs(omega - context);
  ContextualSample s;
  s.omega = Eigen::VectorXd::Constant(1, omega);
  s.context = Eigen::VectorXd::Constant(1, context);
  s.closest_goal_error_m = kTolerance * std::exp(4.0 * (distance - 0.1) / 0.1 * 0.25);
  s.success = distance < 0.1;
  return s;
}

ModelBoxes unit_boxes() {
  return {Eigen::VectorXd::Zero(1), Eigen::VectorXd::Ones(1), Eigen::VectorXd::Zero(1), Eigen::VectorXd::Ones(1), kTolerance};
}

std::vector<ContextualSample> experience_between(double low, double high) {
  std::vector<ContextualSample> samples;
  for (double c = low; c <= high + 1e-9; c += 0.1)
    for (double w = 0.05; w < 1.0; w += 0.15) samples.push_back(sample_at(w, c));
  return samples;
}

TEST(ContextualModel, TheBestOmegaFollowsTheContextBetweenTheContextsSeen) {
  const ContextualModel model(unit_boxes(), experience_between(0.1, 0.9));
  for (double c : {0.25, 0.45, 0.65}) {
    const Recommendation r = model.best(Eigen::VectorXd::Constant(1, c));
    EXPECT_LT(std::abs(r.omega(0) - c), 0.1) << "context " << c;
    EXPECT_GT(r.success_probability, 0.5) << "context " << c;
    EXPECT_LT(r.goal_error_m, kTolerance) << "context " << c;
    Eigen::MatrixXd far(1, 1);
    far << (c < 0.5 ? 0.95 : 0.05);
    EXPECT_LT(model.success_probability(far, Eigen::VectorXd::Constant(1, c))(0), 0.05) << "context " << c;
  }
  EXPECT_EQ(model.length_scales().size(), 2);
}

TEST(ContextualModel, ATrialThatFailedWhereTheModelHopedMovesTheBestAway) {
  ContextualModel model(unit_boxes(), experience_between(0.1, 0.5));
  const Eigen::VectorXd context = Eigen::VectorXd::Constant(1, 0.8);
  const Recommendation first = model.best(context);
  for (int k = 0; k < 3; ++k) model.add({first.omega, context, 0.2, false, false});
  const Recommendation second = model.best(context);
  Eigen::MatrixXd at(1, 1);
  at << first.omega(0);
  EXPECT_LT(model.success_probability(at, context)(0), 0.05);
  EXPECT_GT(std::abs(second.omega(0) - first.omega(0)), 0.02);
}

TEST(ContextualModel, BadInputsAreRefused) {
  expect_error_mentioning([] { ContextualModel(unit_boxes(), {}); }, {"no trial with a goal error"});
  std::vector<ContextualSample> wrong = experience_between(0.1, 0.2);
  wrong.front().context = Eigen::VectorXd::Constant(2, 0.1);
  expect_error_mentioning([&] { ContextualModel(unit_boxes(), wrong); }, {"2 context values", "the model 1 and 1"});
  std::vector<ContextualSample> far = experience_between(0.1, 0.2);
  far.front().omega(0) = 7.0;
  expect_error_mentioning([&] { ContextualModel(unit_boxes(), far); }, {"far outside the boxes", "7"});
}

// Records what it is asked; suggests 0.5 always.
class Recorder final : public optimizers::Optimizer {
 public:
  std::string name() const override { return "recorder"; }
  Eigen::VectorXd suggest() override {
    ++suggested;
    return Eigen::VectorXd::Constant(1, 0.5);
  }
  void observe(const Eigen::VectorXd&, double) override { ++observed; }
  Eigen::VectorXd recommendation() const override { return Eigen::VectorXd::Constant(1, 0.5); }
  int suggested = 0, observed = 0;
};

TEST(WarmStartOptimizer, ProposesTheModelsBestUntilASuccessThenHandsOver) {
  auto recorder = std::make_unique<Recorder>();
  Recorder& inner = *recorder;
  WarmStartOptimizer warm(std::move(recorder), ContextualModel(unit_boxes(), experience_between(0.1, 0.9)),
                          Eigen::VectorXd::Constant(1, 0.35));
  const auto tell = [&](const Eigen::VectorXd& x) {
    const ContextualSample s = sample_at(x(0), 0.35);
    warm.observe(x, s.success ? 0.1 : 1.0);
    warm.observe_facts(x, {s.success, false, s.closest_goal_error_m});
  };
  tell(Eigen::VectorXd::Constant(1, 0.9));  // the nominal trial fails
  const Eigen::VectorXd first = warm.suggest();
  EXPECT_LT(std::abs(first(0) - 0.35), 0.1);
  EXPECT_EQ(warm.suggest(), first) << "asked again before the trial is told: the same point";
  EXPECT_EQ(warm.warm_trials(), 1);
  EXPECT_EQ(inner.suggested, 0);
  EXPECT_FALSE(warm.confidence().has_value());
  tell(first);
  EXPECT_EQ(warm.warm_trials(), 1);
  (void)warm.suggest();
  EXPECT_EQ(inner.suggested, 1) << "after the success the wrapped optimiser suggests";
  EXPECT_EQ(inner.observed, 2) << "and it has seen every trial";
}

TEST(WarmStartOptimizer, ReflectedAxesCrossBetweenTheModelAndTheOptimiser) {
  WarmStartOptimizer warm(std::make_unique<Recorder>(), ContextualModel(unit_boxes(), experience_between(0.1, 0.9)),
                          Eigen::VectorXd::Constant(1, 0.25), {}, {true});
  EXPECT_LT(std::abs(warm.suggest()(0) - 0.75), 0.1) << "the optimiser's coordinates are lo + hi - omega";
}

std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("wbtune-experience-tests-" + std::to_string(::getpid())) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir.parent_path());
  return dir;
}

TEST(ExperienceRuns, ASecondRunWarmFromTheFirstSucceedsAtItsFirstTrialAndAnotherScenariosStoreIsRefused) {
  const auto dir = fresh_dir("obstacle");
  const std::string store = (dir.parent_path() / "obstacle.sqlite").string();
  std::filesystem::remove(store);
  const scenario::TrialRunner runner(scenario::load_scenario(std::string(WBTUNE_SOURCE_DIR) + "/scenarios/obstacle_avoidance.yaml"));
  optim::TaskOptimizationOptions options;
  options.experience = optim::ExperienceOptions{store, true, {}};
  options.out_dir = (dir / "cold").string();
  const record::RunSummary cold = optim::optimize_task(runner, options);
  ASSERT_FALSE(cold.nominal.success);
  options.out_dir = (dir / "warm").string();
  const record::RunSummary warm = optim::optimize_task(runner, options);
  const record::TrialLogFile log = record::read_trial_log(dir / "warm" / "trials.jsonl");
  ASSERT_GE(log.records.size(), 2u);
  EXPECT_FALSE(log.records[0].success);
  EXPECT_TRUE(log.records[1].success) << "the recommendation of the cold run's experience";
  EXPECT_EQ(log.records[1].context.at("plate_height_m"), 0.12);
  const ExperienceStore read = ExperienceStore::open(store, optim::store_identity(runner), OpenMode::read_only);
  EXPECT_EQ(read.runs().size(), 2u);
  EXPECT_EQ(read.trial_count(), static_cast<std::size_t>(cold.trials + warm.trials));

  const scenario::TrialRunner other(scenario::load_scenario(std::string(WBTUNE_SOURCE_DIR) + "/scenarios/push_reach.yaml"));
  optim::TaskOptimizationOptions refused;
  refused.experience = optim::ExperienceOptions{store, true, {}};
  refused.out_dir = (dir / "push").string();
  EXPECT_THROW(optim::optimize_task(other, refused), StoreRefused);
  EXPECT_FALSE(std::filesystem::exists(dir / "push")) << "a refused store leaves --out untouched";
}

}  // namespace
}  // namespace wbtune::experience

namespace wbtune::experience {
namespace {

struct StopHere {};

// A run stopped after its first optimisation trial and resumed after another run has grown the
// store learns from the trials it began with, so it suggests what it logged (the resume checks
// that) and completes its own row of the store.
TEST(ExperienceRuns, AResumedRunLearnsFromTheTrialsItBeganWithAndCompletesItsRow) {
  const auto dir = std::filesystem::temp_directory_path() / ("wbtune-experience-tests-" + std::to_string(::getpid())) / "resume";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string store = (dir / "store.sqlite").string();
  const scenario::Scenario file = scenario::load_scenario(std::string(WBTUNE_SOURCE_DIR) + "/scenarios/obstacle_avoidance.yaml");
  const auto run = [&](const Eigen::Vector2d& context, const std::string& out, bool resume, int stop_after) {
    const scenario::TrialRunner runner(scenario::with_context(file, context));
    optim::TaskOptimizationOptions options;
    options.experience = optim::ExperienceOptions{store, true, {}};
    options.out_dir = (dir / out).string();
    options.resume = resume;
    options.max_trials = 6;
    options.on_trial = [stop_after](const record::TrialRecord& t) {
      if (t.trial == stop_after) throw StopHere{};
    };
    return optim::optimize_task(runner, options);
  };
  run(Eigen::Vector2d(0.12, 1.0), "first", false, -1);
  EXPECT_THROW(run(Eigen::Vector2d(0.10, 0.9), "stopped", false, 1), StopHere);
  const record::RunInfo began = record::read_run_info(dir / "stopped" / "run.json");
  ASSERT_TRUE(began.experience);
  run(Eigen::Vector2d(0.15, 1.2), "between", false, -1);
  const record::RunSummary resumed = run(Eigen::Vector2d(0.10, 0.9), "stopped", true, -1);
  EXPECT_EQ(record::read_run_info(dir / "stopped" / "run.json").experience, began.experience);
  const ExperienceStore read = ExperienceStore::open(store, optim::store_identity(scenario::TrialRunner(file)), OpenMode::read_only);
  std::size_t in_row = 0;
  for (const StoredTrial& t : read.trials()) in_row += t.run_id == began.experience->run ? 1 : 0;
  EXPECT_EQ(in_row, static_cast<std::size_t>(resumed.trials)) << "every trial of the resumed run, once, in its own row";
  EXPECT_EQ(read.runs().size(), 3u);
  expect_error_mentioning([&] {
    const scenario::TrialRunner runner(scenario::with_context(file, Eigen::Vector2d(0.10, 0.9)));
    optim::TaskOptimizationOptions options;
    options.out_dir = (dir / "stopped").string();
    options.resume = true;
    (void)optim::optimize_task(runner, options);
  }, {"run.json", "experience"});
}

}  // namespace
}  // namespace wbtune::experience
