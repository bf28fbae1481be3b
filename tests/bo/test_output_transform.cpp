// Output transform: the Yeo-Johnson map against its inverse and derivative, the lambda fit
// recovering a known lambda, and the fitted transform's targets being standardised and
// mapping back to the costs.
#include "wbtune/bo/output_transform.hpp"
#include "wbtune/bo/random.hpp"

#include "../common/expect_error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace wbtune::bo;

namespace {

double mean_of(const std::vector<double>& v) {
  double sum = 0.0;
  for (double x : v) sum += x;
  return sum / static_cast<double>(v.size());
}

double deviation_of(const std::vector<double>& v) {
  const double m = mean_of(v);
  double sum = 0.0;
  for (double x : v) sum += (x - m) * (x - m);
  return std::sqrt(sum / static_cast<double>(v.size() - 1));
}

}  // namespace

TEST(YeoJohnson, LambdaOneIsTheIdentityAndTheEndsAreLogarithms) {
  for (double u : {-3.0, -0.2, 0.0, 0.7, 5.0}) {
    EXPECT_NEAR(yeo_johnson(1.0, u), u, 1e-15 * (1.0 + std::abs(u)));
    if (u >= 0.0) {
      EXPECT_NEAR(yeo_johnson(0.0, u), std::log1p(u), 1e-15);
    } else {
      EXPECT_NEAR(yeo_johnson(2.0, u), -std::log1p(-u), 1e-15);
    }
  }
}

TEST(YeoJohnson, InverseAndDerivativeMatchTheForwardMap) {
  for (double lambda : {0.0, 1e-9, 0.3, 1.0, 1.7, 2.0 - 1e-9, 2.0}) {
    double previous = -1e300;
    for (double u = -6.0; u <= 6.0; u += 0.25) {
      const double z = yeo_johnson(lambda, u);
      EXPECT_GT(z, previous) << "strictly increasing, lambda " << lambda;
      previous = z;
      EXPECT_NEAR(yeo_johnson_inverse(lambda, z), u, 1e-12 * (1.0 + std::abs(u))) << "lambda " << lambda;
      const double h = 1e-6;
      const double fd = (yeo_johnson_inverse(lambda, z + h) - yeo_johnson_inverse(lambda, z - h)) / (2.0 * h);
      EXPECT_NEAR(yeo_johnson_inverse_derivative(lambda, z), fd, 1e-6 * (1.0 + std::abs(fd))) << "lambda " << lambda;
    }
  }
}

TEST(YeoJohnson, LambdaOutsideZeroToTwoIsRejected) {
  expect_error_mentioning([] { yeo_johnson(-0.5, 1.0); }, {"lambda", "-0.5", "[0, 2]"});
  expect_error_mentioning([] { yeo_johnson_inverse(2.5, 1.0); }, {"lambda", "2.5"});
  expect_error_mentioning([] { fit_yeo_johnson_lambda(Eigen::VectorXd::Ones(1)); }, {"at least 2"});
}

TEST(YeoJohnson, FitRecoversTheLambdaThatMadeTheDataGaussian) {
  // u = psi^-1(z) with z standard normal: the fit must find lambda0 again.
  Random random(5);
  for (double lambda0 : {0.4, 1.0, 1.6}) {
    Eigen::VectorXd u(4000);
    for (Eigen::Index i = 0; i < u.size(); ++i) u[i] = yeo_johnson_inverse(lambda0, random.normal());
    EXPECT_NEAR(fit_yeo_johnson_lambda(u), lambda0, 0.08) << "lambda0 " << lambda0;
  }
  // Strong right skew (log-normal) drives lambda to the lower end, left skew to the upper.
  Eigen::VectorXd right(500), left(500);
  for (Eigen::Index i = 0; i < right.size(); ++i) {
    right[i] = std::exp(1.5 * random.normal());
    left[i] = -right[i];
  }
  EXPECT_LT(fit_yeo_johnson_lambda(right), 0.3);
  EXPECT_GT(fit_yeo_johnson_lambda(left), 1.7);
}

TEST(OutputTransform, WithoutWarpingItIsTheAffineMapOfBefore) {
  const std::vector<double> ys = {3.0, 1.0, 4.0, 1.5, 9.0};
  const OutputTransform plain = OutputTransform::fit(ys, 2.0, false, OutputWarping::none);
  EXPECT_FALSE(plain.warped());
  EXPECT_EQ(plain.to_gp(5.0), 3.0);
  EXPECT_EQ(plain.from_gp(3.0), 5.0);
  const OutputTransform standardised = OutputTransform::fit(ys, mean_of(ys), true, OutputWarping::none);
  EXPECT_DOUBLE_EQ(standardised.scale(), deviation_of(ys));
  EXPECT_EQ(standardised.from_gp_derivative(0.7), standardised.scale());
  // Too few costs, or all equal, leave the costs unscaled and unwarped.
  EXPECT_FALSE(OutputTransform::fit({1.0, 2.0}, 1.5, true, OutputWarping::yeo_johnson).warped());
  const OutputTransform flat = OutputTransform::fit({2.0, 2.0, 2.0, 2.0}, 2.0, true, OutputWarping::yeo_johnson);
  EXPECT_FALSE(flat.warped());
  EXPECT_EQ(flat.scale(), 1.0);
  expect_error_mentioning([&] { OutputTransform::fit(ys, 0.0, false, OutputWarping::yeo_johnson); },
                          {"standardize_outputs"});
}

TEST(OutputTransform, WarpedTargetsAreStandardisedAndMapBackToTheCosts) {
  // Skewed costs: many near 1, a tail of bad trials up to 60.
  Random random(9);
  std::vector<double> ys;
  for (int i = 0; i < 40; ++i) ys.push_back(1.0 + std::exp(2.0 * random.normal()));
  const OutputTransform t = OutputTransform::fit(ys, mean_of(ys), true, OutputWarping::yeo_johnson);
  ASSERT_TRUE(t.warped());
  EXPECT_LT(t.lambda(), 1.0);  // the long upper tail is compressed
  std::vector<double> targets;
  for (double y : ys) targets.push_back(t.to_gp(y));
  EXPECT_NEAR(mean_of(targets), 0.0, 1e-12);
  EXPECT_NEAR(deviation_of(targets), 1.0, 1e-12);
  for (double y : ys) {
    EXPECT_NEAR(t.from_gp(t.to_gp(y)), y, 1e-10 * (1.0 + std::abs(y)));
    const double g = t.to_gp(y), h = 1e-6;
    const double fd = (t.from_gp(g + h) - t.from_gp(g - h)) / (2.0 * h);
    EXPECT_NEAR(t.from_gp_derivative(g), fd, 1e-5 * (1.0 + std::abs(fd)));
  }
  // Every GP value maps back to a finite cost (lambda in [0, 2] keeps psi onto the reals).
  for (double g : {-50.0, -5.0, 5.0, 50.0}) EXPECT_TRUE(std::isfinite(t.from_gp(g))) << g;
}
