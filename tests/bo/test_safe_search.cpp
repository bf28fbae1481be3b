// Safe exploration (safe_search.hpp) in the optimiser: on a bowl whose minimum lies in a
// region where trials fail, the default preset with safety fails far less often than without,
// still finds the best safe cost, and keeps its initial design out of the predicted failures;
// when every trial fails it says that no candidate met the bound; the paper preset has none.
#include "wbtune/bo/bayesian_optimizer.hpp"
#include "wbtune/common/error.hpp"
#include "wbtune/record/bo_settings_json.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>

using namespace wbtune::bo;

namespace {

// A bowl whose minimum (0.9, 0.5) lies where trials fail: beyond x0 = 0.5, or beyond the
// diagonal x0 + x1 = 1.2. The nominal point (0.2, 0.5) is safe.
struct Problem {
  bool diagonal = false;
  bool fails(const Eigen::VectorXd& x) const { return diagonal ? x[0] + x[1] > 1.2 : x[0] > 0.5; }
};
double bowl(const Eigen::VectorXd& x) { return (x[0] - 0.9) * (x[0] - 0.9) + (x[1] - 0.5) * (x[1] - 0.5); }
constexpr double kPenalty = 2.0;

struct Outcome {
  int failures = 0;
  int design_failures = 0;  // among trials 1..5, the initial design
  double best_safe = std::numeric_limits<double>::infinity();
};

Outcome run(const Problem& problem, Settings settings, std::uint64_t seed, int trials) {
  settings.seed = seed;
  BayesianOptimizer bo(SearchSpace(Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1)), settings, Eigen::Vector2d(0.2, 0.5));
  Outcome out;
  for (int i = 0; i < trials; ++i) {
    const Eigen::VectorXd x = bo.suggest();
    const bool failed = problem.fails(x);
    out.failures += failed;
    if (failed && i >= 1 && i <= 5) ++out.design_failures;
    if (!failed) out.best_safe = std::min(out.best_safe, bowl(x));
    bo.observe(x, failed ? kPenalty : bowl(x), failed);
  }
  return out;
}

// The default preset as the optimiser's caller resolves it for a robot that can fall.
Settings safe() {
  Settings s = default_settings();
  s.safety.floating_base_only = false;
  return s;
}

Settings unsafe() {
  Settings s = safe();
  s.safety.mode = SafetyMode::off;
  return s;
}

}  // namespace

TEST(SafeSearch, KeepsTheInitialDesignOutOfPredictedFailuresAndFindsTheSameBestCost) {
  // Measured (6 seeds, 25 trials): design failures 6 against 17 (x0 > 0.5) and 6 against 14
  // (diagonal); all failures 23 against 25 and 21 against 23: after the design, refining a
  // minimum on the boundary costs a failed trial now and then, with or without safety.
  for (const bool diagonal : {false, true}) {
    const Problem problem{diagonal};
    int safe_failures = 0, unsafe_failures = 0, safe_design = 0, unsafe_design = 0;
    double safe_best = 0.0, unsafe_best = 0.0;
    for (std::uint64_t seed = 1; seed <= 6; ++seed) {
      const Outcome on = run(problem, safe(), seed, 25);
      const Outcome off = run(problem, unsafe(), seed, 25);
      safe_failures += on.failures;
      unsafe_failures += off.failures;
      safe_design += on.design_failures;
      unsafe_design += off.design_failures;
      safe_best += on.best_safe / 6.0;
      unsafe_best += off.best_safe / 6.0;
    }
    SCOPED_TRACE(diagonal ? "diagonal boundary" : "boundary x0 = 0.5");
    EXPECT_LE(2 * safe_design, unsafe_design) << safe_design << " design failures with safety, " << unsafe_design << " without";
    EXPECT_LE(safe_failures, unsafe_failures);
    EXPECT_LT(safe_best, unsafe_best + 0.01);
  }
}

TEST(SafeSearch, SaysSoWhenNoCandidateMeetsTheBound) {
  Settings s = safe();
  s.seed = 2;
  BayesianOptimizer bo(SearchSpace(Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1)), s, Eigen::Vector2d(0.5, 0.5));
  EXPECT_FALSE(bo.last_safety());  // the nominal trial: nothing to predict from
  for (int i = 0; i < 12; ++i) {
    const Eigen::VectorXd x = bo.suggest();
    if (i > 0) {
      ASSERT_TRUE(bo.last_safety());
      EXPECT_FALSE(bo.last_safety()->meets_bound) << "trial " << i;
      EXPECT_GT(bo.last_safety()->failure_probability, s.safety.max_failure_probability);
    }
    bo.observe(x, kPenalty, true);
  }
  // The least risky point is far from the failures: at least 0.1 from every trial.
  const Eigen::VectorXd x = bo.suggest();
  double nearest = 1e9;
  for (const Observation& o : bo.observations()) nearest = std::min(nearest, (o.x - x).norm());
  EXPECT_GT(nearest, 0.1);
}

TEST(SafeSearch, ThePaperPresetModeOffAndTheUnresolvedDefaultHaveNoClassifier) {
  // The engine alone does not know whether its trials can fail: floating_base_only stays
  // unresolved, and the default preset then has no classifier (test functions, Python).
  BayesianOptimizer alone(SearchSpace(Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1)), default_settings(), Eigen::Vector2d(0.5, 0.5));
  alone.observe(alone.suggest(), 1.0, true);
  (void)alone.suggest();
  EXPECT_FALSE(alone.last_safety());
  EXPECT_FALSE(alone.failure_model());
  BayesianOptimizer paper(SearchSpace(Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1)), paper_settings(), Eigen::Vector2d(0.5, 0.5));
  paper.observe(paper.suggest(), 1.0, true);
  (void)paper.suggest();
  EXPECT_FALSE(paper.last_safety());
  EXPECT_FALSE(paper.failure_model());
  BayesianOptimizer off(SearchSpace(Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1)), unsafe(), Eigen::Vector2d(0.5, 0.5));
  off.observe(off.suggest(), 1.0, true);
  (void)off.suggest();
  EXPECT_FALSE(off.last_safety());
}

TEST(SafeSearch, SettingsAreCheckedAndReadFromJson) {
  const Settings s = wbtune::record::bo_settings_from_json(
      nlohmann::json::parse(R"({"safety": {"mode": "expand", "max_failure_probability": 0.1}})"), default_settings());
  EXPECT_EQ(s.safety.mode, SafetyMode::expand);
  EXPECT_DOUBLE_EQ(s.safety.max_failure_probability, 0.1);
  EXPECT_EQ(wbtune::record::to_json(s)["safety"]["mode"], "expand");
  Settings bad = safe();
  bad.safety.max_failure_probability = 1.0;
  try {
    check_settings(bad, 2);
    FAIL() << "a bound of 1 was accepted";
  } catch (const wbtune::Error& e) {
    EXPECT_NE(std::string(e.what()).find("safety.max_failure_probability is 1"), std::string::npos) << e.what();
  }
  Settings grid = paper_settings();
  grid.safety.mode = SafetyMode::bound;
  grid.safety.floating_base_only = false;
  EXPECT_THROW(check_settings(grid, 2), wbtune::Error);
  EXPECT_THROW(wbtune::record::bo_settings_from_json(nlohmann::json::parse(R"({"safety": {"mode": "sometimes"}})"),
                                                     default_settings()),
               wbtune::Error);
}
