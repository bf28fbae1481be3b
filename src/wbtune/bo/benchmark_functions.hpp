#pragma once
// Standard global-optimisation test functions (minimisation) with their known minima, for
// tests and benchmarks of the optimiser. Inputs are in each function's usual real domain.
#include <Eigen/Core>

#include <cmath>
#include <functional>
#include <numbers>
#include <string>

namespace wbtune::bo {

struct BenchmarkFunction {
  std::string name;
  Eigen::VectorXd lower;
  Eigen::VectorXd upper;
  double minimum;
  std::function<double(const Eigen::VectorXd&)> f;
};

inline BenchmarkFunction branin() {
  return {"branin", Eigen::Vector2d(-5.0, 0.0), Eigen::Vector2d(10.0, 15.0), 0.397887357729738,
          [](const Eigen::VectorXd& x) {
            constexpr double pi = std::numbers::pi;
            const double b = 5.1 / (4.0 * pi * pi), c = 5.0 / pi, t = 1.0 / (8.0 * pi);
            const double u = x[1] - b * x[0] * x[0] + c * x[0] - 6.0;
            return u * u + 10.0 * (1.0 - t) * std::cos(x[0]) + 10.0;
          }};
}

inline BenchmarkFunction six_hump_camel() {
  return {"six_hump_camel", Eigen::Vector2d(-3.0, -2.0), Eigen::Vector2d(3.0, 2.0), -1.031628453489877,
          [](const Eigen::VectorXd& x) {
            const double a = x[0] * x[0], b = x[1] * x[1];
            return (4.0 - 2.1 * a + a * a / 3.0) * a + x[0] * x[1] + (-4.0 + 4.0 * b) * b;
          }};
}

inline BenchmarkFunction hartmann3() {
  return {"hartmann3", Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones(), -3.86278214782076,
          [](const Eigen::VectorXd& x) {
            static const double alpha[4] = {1.0, 1.2, 3.0, 3.2};
            static const double a[4][3] = {{3, 10, 30}, {0.1, 10, 35}, {3, 10, 30}, {0.1, 10, 35}};
            static const double p[4][3] = {
                {0.3689, 0.1170, 0.2673}, {0.4699, 0.4387, 0.7470}, {0.1091, 0.8732, 0.5547}, {0.0381, 0.5743, 0.8828}};
            double sum = 0.0;
            for (int i = 0; i < 4; ++i) {
              double inner = 0.0;
              for (int j = 0; j < 3; ++j) inner += a[i][j] * (x[j] - p[i][j]) * (x[j] - p[i][j]);
              sum -= alpha[i] * std::exp(-inner);
            }
            return sum;
          }};
}

inline BenchmarkFunction hartmann6() {
  return {"hartmann6", Eigen::VectorXd::Zero(6), Eigen::VectorXd::Ones(6), -3.32236801141551,
          [](const Eigen::VectorXd& x) {
            static const double alpha[4] = {1.0, 1.2, 3.0, 3.2};
            static const double a[4][6] = {{10, 3, 17, 3.5, 1.7, 8},
                                           {0.05, 10, 17, 0.1, 8, 14},
                                           {3, 3.5, 1.7, 10, 17, 8},
                                           {17, 8, 0.05, 10, 0.1, 14}};
            static const double p[4][6] = {{0.1312, 0.1696, 0.5569, 0.0124, 0.8283, 0.5886},
                                           {0.2329, 0.4135, 0.8307, 0.3736, 0.1004, 0.9991},
                                           {0.2348, 0.1451, 0.3522, 0.2883, 0.3047, 0.6650},
                                           {0.4047, 0.8828, 0.8732, 0.5743, 0.1091, 0.0381}};
            double sum = 0.0;
            for (int i = 0; i < 4; ++i) {
              double inner = 0.0;
              for (int j = 0; j < 6; ++j) inner += a[i][j] * (x[j] - p[i][j]) * (x[j] - p[i][j]);
              sum -= alpha[i] * std::exp(-inner);
            }
            return sum;
          }};
}

}  // namespace wbtune::bo
