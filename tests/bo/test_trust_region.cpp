// The TuRBO-style trust region (bo/trust_region.hpp): the length schedule replayed by hand,
// the box's shape and volume, the acquisition search kept inside it, and a BO run whose every
// suggestion after the design lies in the region around its best sample.
#include "wbtune/bo/acquisition_search.hpp"
#include "wbtune/bo/bayesian_optimizer.hpp"
#include "wbtune/bo/trust_region.hpp"
#include "wbtune/common/error.hpp"
#include "wbtune/record/bo_settings_json.hpp"
#include "wbtune/record/bo_state_json.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <vector>

using namespace wbtune::bo;
namespace record = wbtune::record;

TEST(TrustRegion, LengthScheduleMatchesHandReplay) {
  TrustRegionSettings s;
  s.enabled = true;
  s.success_tolerance = 2;
  s.failure_tolerance = 3;
  // Design: 2 samples (best 5). Then: 4 (better), 3 (better) -> doubled to 1.6 (max),
  // then 3, 3, 3 (no better) -> halved to 0.8, then failed, failed, failed -> 0.4.
  const std::vector<double> costs{5, 6, 4, 3, 3, 3, 3, 0, 0, 0};
  const std::vector<bool> failed{false, false, false, false, false, false, false, true, true, true};
  TrustRegionState st = replay_trust_region(s, costs, failed, 2, 2);
  EXPECT_DOUBLE_EQ(st.length, 0.4);
  EXPECT_EQ(st.failures, 0);
  EXPECT_EQ(st.successes, 0);
  // The improvement must exceed 1e-3 of the best: 3 -> 2.999 is not better.
  st = replay_trust_region(s, {3, 2.999, 2.999, 2.999}, {false, false, false, false}, 1, 2);
  EXPECT_DOUBLE_EQ(st.length, 0.4);
  // Failure tolerance 0 means max(4, dimension): 5 non-improving samples in 5-D halve it once.
  s.failure_tolerance = 0;
  st = replay_trust_region(s, {1, 2, 2, 2, 2, 2}, std::vector<bool>(6, false), 1, 5);
  EXPECT_DOUBLE_EQ(st.length, 0.4);
  st = replay_trust_region(s, {1, 2, 2, 2, 2}, std::vector<bool>(5, false), 1, 5);
  EXPECT_DOUBLE_EQ(st.length, 0.8);
  EXPECT_EQ(st.failures, 4);
}

TEST(TrustRegion, RestartsAtTheInitialLengthBelowTheMinimum) {
  TrustRegionSettings s;
  s.failure_tolerance = 1;
  s.initial_length = 0.8;
  s.min_length = 0.3;
  // 0.8 -> 0.4 -> 0.2 < 0.3: back to 0.8, one restart.
  const TrustRegionState st = replay_trust_region(s, {1, 2, 2}, {false, false, false}, 1, 2);
  EXPECT_DOUBLE_EQ(st.length, 0.8);
  EXPECT_EQ(st.restarts, 1);
}

TEST(TrustRegion, BoxKeepsTheVolumeAndFollowsTheLengthScales) {
  const Eigen::Vector3d centre(0.5, 0.5, 0.5);
  const Eigen::Vector3d ls(0.1, 0.2, 0.4);  // geometric mean 0.2: weights 0.5, 1, 2
  const UnitBox box = trust_region_box(centre, ls, 0.4);
  const Eigen::Vector3d edge = box.upper - box.lower;
  EXPECT_NEAR(edge[0], 0.2, 1e-15);
  EXPECT_NEAR(edge[1], 0.4, 1e-15);
  EXPECT_NEAR(edge[2], 0.8, 1e-15);
  EXPECT_NEAR(edge.prod(), std::pow(0.4, 3), 1e-15);
  // Near a corner it is cut to the unit cube.
  const UnitBox cut = trust_region_box(Eigen::Vector3d(0.05, 0.5, 0.95), ls, 0.4);
  EXPECT_DOUBLE_EQ(cut.lower[0], 0.0);
  EXPECT_NEAR(cut.upper[0], 0.15, 1e-15);
  EXPECT_DOUBLE_EQ(cut.upper[2], 1.0);
  EXPECT_NEAR(cut.lower[2], 0.55, 1e-15);
  // One shared length scale: a cube.
  const UnitBox cube = trust_region_box(centre, Eigen::VectorXd::Constant(1, 0.3), 0.2);
  EXPECT_NEAR((cube.upper - cube.lower).maxCoeff(), 0.2, 1e-15);
  EXPECT_NEAR((cube.upper - cube.lower).minCoeff(), 0.2, 1e-15);
}

TEST(TrustRegion, AcquisitionSearchStaysInTheRegion) {
  // The mean's minimum (0.8, 0.8) lies outside the region [0.1, 0.4]^2: the search must return
  // the region's best point, its corner nearest the minimum.
  GaussianProcess gp(2, Kernel(KernelType::squared_exponential, Eigen::Vector2d(0.4, 0.4), 1.0), 0.0, 0.0, 1e-10);
  for (double a : {0.0, 0.25, 0.5, 0.75, 1.0})
    for (double b : {0.0, 0.25, 0.5, 0.75, 1.0}) gp.add_sample(Eigen::Vector2d(a, b), (a - 0.8) * (a - 0.8) + (b - 0.8) * (b - 0.8));
  AcquisitionSettings s;
  s.type = AcquisitionType::lcb_std;
  s.kappa_schedule = KappaSchedule::constant;
  s.kappa = 0.0;
  const Acquisition acquisition(s, 1, 2, 0.0);
  const UnitBox region{Eigen::Vector2d(0.1, 0.1), Eigen::Vector2d(0.4, 0.4)};
  Random random(3);
  const AcquisitionMinimum m = minimize_continuous(gp, acquisition, ContinuousSearchSettings{}, random, &region);
  EXPECT_NEAR(m.unit_point[0], 0.4, 1e-6);
  EXPECT_NEAR(m.unit_point[1], 0.4, 1e-6);
  const UnitBox outside{Eigen::Vector2d(0.1, 0.1), Eigen::Vector2d(0.4, 1.2)};
  EXPECT_THROW(minimize_continuous(gp, acquisition, ContinuousSearchSettings{}, random, &outside), wbtune::Error);
}

TEST(TrustRegion, EverySuggestionLiesInTheRegionAroundTheBestSample) {
  const int d = 6;
  Settings settings = default_settings();
  settings.trust_region.enabled = true;
  settings.seed = 4;
  BayesianOptimizer bo(SearchSpace(Eigen::VectorXd::Zero(d), Eigen::VectorXd::Ones(d)), settings);
  auto f = [](const Eigen::VectorXd& x) { return (x.array() - 0.3).square().sum(); };
  std::vector<double> ys;
  std::vector<bool> failed;
  std::vector<Eigen::VectorXd> xs;
  for (int i = 0; i < 25; ++i) {
    const Eigen::VectorXd x = bo.suggest();
    if (i >= settings.initial_points) {
      const TrustRegionState st = replay_trust_region(settings.trust_region, ys, failed, settings.initial_points, d);
      std::size_t best = 0;
      for (std::size_t k = 1; k < ys.size(); ++k)
        if (ys[k] < ys[best]) best = k;
      // The kernel suggest() refitted, which the region was built from.
      const Eigen::VectorXd scales = bo.model().kernel().length_scales();
      const UnitBox box = trust_region_box(xs[best], scales, st.length);
      EXPECT_TRUE(((x - box.lower).array() >= -1e-12).all() && ((box.upper - x).array() >= -1e-12).all()) << "step " << i;
    }
    const double y = f(x);
    bo.observe(x, y);
    xs.push_back(x);
    ys.push_back(y);
    failed.push_back(false);
  }
  EXPECT_LT(bo.best().y, 0.05);
}

TEST(TrustRegion, ABatchsLiesLeaveTheRegionAsTheTrialsSetIt) {
  // With failure tolerance 1 every non-improving trial halves the region. A lie (a stand-in for
  // a trial still running, batch_proposal.hpp) must not: it is no evidence.
  const int d = 2;
  Settings settings = default_settings();
  settings.trust_region.enabled = true;
  settings.trust_region.failure_tolerance = 1;
  settings.seed = 2;
  BayesianOptimizer bo(SearchSpace(Eigen::VectorXd::Zero(d), Eigen::VectorXd::Ones(d)), settings);
  auto f = [](const Eigen::VectorXd& x) { return (x.array() - 0.3).square().sum(); };
  for (int i = 0; i < settings.initial_points + 3; ++i) {
    const Eigen::VectorXd x = bo.suggest();
    bo.observe(x, f(x));
  }
  const Eigen::VectorXd x = bo.suggest();  // refits the kernel, which the box follows
  const std::optional<UnitBox> before = bo.trust_region();
  ASSERT_TRUE(before.has_value());
  const double worst = 10.0;  // far above every cost seen: a real trial of this cost halves the region

  BayesianOptimizer believer = bo;
  believer.observe_believed(x, worst);
  const std::optional<UnitBox> with_lie = believer.trust_region();
  ASSERT_TRUE(with_lie.has_value());
  // The same centre, length and length scales (observing refits nothing): the same box.
  EXPECT_LT((with_lie->lower - before->lower).cwiseAbs().maxCoeff(), 1e-12) << "a lie moved or shrank the region";
  EXPECT_LT((with_lie->upper - before->upper).cwiseAbs().maxCoeff(), 1e-12) << "a lie moved or shrank the region";
  EXPECT_THROW(believer.observe(x, 0.0), wbtune::Error);  // trials come before lies
  // The same lie round-trips through the saved state.
  const BayesianOptimizer restored = BayesianOptimizer::from_state(record::bo_state_from_json(record::to_json(believer.state())));
  EXPECT_NEAR((restored.trust_region()->upper - with_lie->upper).norm(), 0.0, 1e-12);

  BayesianOptimizer real = bo;
  real.observe(x, worst);
  const std::optional<UnitBox> after_trial = real.trust_region();
  ASSERT_TRUE(after_trial.has_value());
  const Eigen::VectorXd edge_before = before->upper - before->lower, edge_trial = after_trial->upper - after_trial->lower;
  EXPECT_LT(edge_trial.prod(), 0.9 * edge_before.prod()) << "a real non-improving trial did not shrink the region";
}

TEST(TrustRegion, SettingsRoundTripAndRefuseAGrid) {
  Settings s = default_settings();
  s.trust_region.enabled = true;
  s.trust_region.failure_tolerance = 7;
  const Settings back = record::bo_settings_from_json(record::to_json(s));
  EXPECT_TRUE(back.trust_region.enabled);
  EXPECT_EQ(back.trust_region.failure_tolerance, 7);
  EXPECT_THROW(check_settings(record::bo_settings_from_json({{"preset", "paper"}, {"trust_region", {{"enabled", true}}}}), 2), wbtune::Error);
  EXPECT_THROW(check_settings(record::bo_settings_from_json({{"trust_region", {{"min_length", 0.0}}}}), 2), wbtune::Error);
  EXPECT_NO_THROW(check_settings(back, 2));
  EXPECT_THROW(record::bo_settings_from_json({{"trust_region", {{"lenght", 0.5}}}}), wbtune::Error);
}
