// Acquisition values against hand-computed numbers, kappa schedules, and gradients of the
// acquisition through the GP against finite differences.
#include "wbtune/bo/acquisition.hpp"
#include "wbtune/bo/acquisition_search.hpp"
#include "wbtune/bo/gaussian_process.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace wbtune::bo;

TEST(Acquisition, KappaSchedulesMatchHandComputation) {
  AcquisitionSettings s;
  s.kappa_schedule = KappaSchedule::paper_text;  // 2 log(0.3 i^2.5 pi^2)
  EXPECT_NEAR(kappa(s, 1, 2), 2.1709739347457284, 1e-14);
  EXPECT_NEAR(kappa(s, 4, 2), 9.102445740345182, 1e-13);
  s.kappa_schedule = KappaSchedule::authors_code;  // 2 ln(i^2.5 + pi^2/3)
  EXPECT_NEAR(kappa(s, 1, 2), 2.9125119888028137, 1e-14);
  EXPECT_NEAR(kappa(s, 4, 2), 7.127191802064643, 1e-13);
  s.kappa_schedule = KappaSchedule::constant;
  s.kappa = 3.5;
  EXPECT_EQ(kappa(s, 7, 2), 3.5);
  s.kappa_schedule = KappaSchedule::srinivas;  // 2 log(i^(d/2+2) pi^2 / (3 delta)), d = 2, i = 2, delta = 0.1
  EXPECT_NEAR(kappa(s, 2, 2), 2.0 * std::log(8.0 * std::numbers::pi * std::numbers::pi / 0.3), 1e-13);
}

TEST(Acquisition, ValuesMatchHandComputation) {
  AcquisitionSettings s;
  s.kappa_schedule = KappaSchedule::constant;
  s.kappa = 4.0;
  s.type = AcquisitionType::lcb_variance;  // mu - 2 var
  EXPECT_DOUBLE_EQ(Acquisition(s, 1, 1, 0.0).value(0.5, 0.09), 0.5 - 2.0 * 0.09);
  s.type = AcquisitionType::lcb_std;  // mu - 2 sigma
  EXPECT_DOUBLE_EQ(Acquisition(s, 1, 1, 0.0).value(0.5, 0.09), 0.5 - 2.0 * 0.3);
  // EI at mu = incumbent, sigma = 1: phi(0) = 1/sqrt(2 pi); PI there = 1/2.
  s.type = AcquisitionType::expected_improvement;
  EXPECT_NEAR(Acquisition(s, 1, 1, 0.0).value(0.0, 1.0), -0.3989422804014327, 1e-15);
  s.type = AcquisitionType::probability_of_improvement;
  EXPECT_NEAR(Acquisition(s, 1, 1, 0.0).value(0.0, 1.0), -0.5, 1e-15);
  // EI with gain 1, sigma 1: Phi(1) + phi(1) = 0.8413447460685429 + 0.24197072451914337.
  s.type = AcquisitionType::expected_improvement;
  EXPECT_NEAR(Acquisition(s, 1, 1, 1.0).value(0.0, 1.0), -(0.8413447460685429 + 0.24197072451914337), 1e-14);
}

TEST(Acquisition, GradientsThroughTheGpMatchFiniteDifferences) {
  GaussianProcess gp(2, Kernel(KernelType::matern52, Eigen::Vector2d(0.3, 0.5), 1.0), 1e-4, 0.0, 1e-10);
  const double xs[6][2] = {{0.1, 0.1}, {0.9, 0.2}, {0.5, 0.5}, {0.2, 0.8}, {0.7, 0.9}, {0.4, 0.3}};
  for (const auto& p : xs) gp.add_sample(Eigen::Vector2d(p[0], p[1]), std::sin(5 * p[0]) * std::cos(3 * p[1]));
  for (auto type : {AcquisitionType::lcb_variance, AcquisitionType::lcb_std, AcquisitionType::expected_improvement,
                    AcquisitionType::probability_of_improvement}) {
    AcquisitionSettings s;
    s.type = type;
    s.kappa_schedule = KappaSchedule::authors_code;
    s.xi = 0.01;
    const Acquisition acquisition(s, 3, 2, -0.4);
    auto value_at = [&](const Eigen::Vector2d& x, Eigen::Vector2d* gradient) {
      double m, v, dm, dv;
      Eigen::VectorXd gm, gv;
      gp.predict_with_gradient(x, m, v, gm, gv);
      const double a = acquisition.value(m, v, dm, dv);
      if (gradient) *gradient = dm * gm + dv * gv;
      return a;
    };
    for (const Eigen::Vector2d& x : {Eigen::Vector2d(0.33, 0.61), Eigen::Vector2d(0.75, 0.45), Eigen::Vector2d(0.05, 0.5)}) {
      Eigen::Vector2d gradient;
      value_at(x, &gradient);
      for (int d = 0; d < 2; ++d) {
        const double h = 1e-6;
        Eigen::Vector2d plus = x, minus = x;
        plus[d] += h;
        minus[d] -= h;
        const double fd = (value_at(plus, nullptr) - value_at(minus, nullptr)) / (2 * h);
        EXPECT_NEAR(gradient[d], fd, 1e-6 * (1.0 + std::abs(fd))) << to_string(type);
      }
    }
  }
}

TEST(AcquisitionSearch, ContinuousSearchReachesTheGridMinimumOfASmoothAcquisition) {
  // With a model whose posterior mean has one clear minimum, pure exploitation (LCB with
  // kappa 0) must find the mean's minimiser at least as well as a fine grid does.
  GaussianProcess gp(2, Kernel(KernelType::squared_exponential, Eigen::Vector2d(0.4, 0.4), 1.0), 0.0, 0.0, 1e-10);
  for (double a : {0.0, 0.25, 0.5, 0.75, 1.0})
    for (double b : {0.0, 0.25, 0.5, 0.75, 1.0})
      gp.add_sample(Eigen::Vector2d(a, b), (a - 0.37) * (a - 0.37) + (b - 0.62) * (b - 0.62));
  AcquisitionSettings s;
  s.type = AcquisitionType::lcb_std;
  s.kappa_schedule = KappaSchedule::constant;
  s.kappa = 0.0;
  const Acquisition acquisition(s, 1, 2, 0.0);
  const AcquisitionMinimum on_grid = minimize_on_grid(gp, acquisition, Grid({101, 101}));
  Random random(2);
  const AcquisitionMinimum continuous = minimize_continuous(gp, acquisition, ContinuousSearchSettings{}, random);
  EXPECT_LE(continuous.value, on_grid.value + 1e-12);
  EXPECT_NEAR(continuous.unit_point[0], 0.37, 0.01);
  EXPECT_NEAR(continuous.unit_point[1], 0.62, 0.01);
}
