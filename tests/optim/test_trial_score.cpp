// What the optimiser sees of a trial (issue 18 item 16): a trial that ended at its first
// control step has no eq. 11 cost, and is a failed trial scored at the failure cost, not an
// error that stops the run; the next trial scored still sets the first-trial scalings.
#include "wbtune/optim/trial_score.hpp"

#include <gmock/gmock.h>

#include <cmath>

namespace wbtune::optim {
namespace {

using ::testing::HasSubstr;

scenario::TrialOutcome outcome_with(int steps, double duration) {
  scenario::TrialOutcome o;
  o.omega = Eigen::VectorXd::Zero(2);
  o.sums.steps = steps;
  o.sums.duration = duration;
  o.sums.tracking = o.sums.goal = o.sums.energy = 1.0 * steps;
  o.sums.tracking_dt = o.sums.goal_dt = o.sums.energy_dt = duration;
  o.sums.max_energy = steps > 0 ? 4.0 : 0.0;
  o.success = true;  // as the runner would say for a goal reached at once
  return o;
}

TEST(TrialScore, TrialEndingAtItsFirstStepIsAFailedTrialAtTheFailureCost) {
  cost::CostNormaliser normaliser{cost::CostOptions{}};
  for (const auto& [steps, duration] : {std::pair{0, 0.0}, std::pair{1, 0.0}}) {
    scenario::TrialOutcome o = outcome_with(steps, duration);
    o.failure = steps ? "fallen: base below 5 m" : "";
    const TrialScore s = score_trial(o, normaliser, 10.0);
    EXPECT_EQ(s.objective, 10.0);
    EXPECT_FALSE(o.success);
    EXPECT_THAT(o.failure, HasSubstr("too_short"));
    if (steps) {
      EXPECT_THAT(o.failure, HasSubstr("fallen: base below 5 m"));  // the simulator's reason is kept
    }
    EXPECT_TRUE(std::isnan(s.cost.total));
    EXPECT_FALSE(normaliser.has_scalings()) << "a trial without a cost must not set J_1";
  }
  // The next trial with a duration is the first one scored: it sets the scalings (J_1 = its j_T).
  scenario::TrialOutcome later = outcome_with(10, 0.1);
  const TrialScore s = score_trial(later, normaliser, 10.0);
  EXPECT_TRUE(normaliser.has_scalings());
  EXPECT_DOUBLE_EQ(s.cost.normalised, 1.0);
  EXPECT_TRUE(later.failure.empty());
}

}  // namespace
}  // namespace wbtune::optim
