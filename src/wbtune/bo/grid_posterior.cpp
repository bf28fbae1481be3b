#include "wbtune/bo/grid_posterior.hpp"

#include "wbtune/common/error.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace wbtune::bo {

GridPosterior::GridPosterior(const GaussianProcess& gp, const Grid& grid) : gp_(gp), grid_(grid) {
  if (grid.dimension() != gp.dimension()) throw Error("bo: grid dimension differs from the GP dimension");
  const Kernel& kernel = gp.kernel();
  const Eigen::Index n = gp.sample_count();
  factorised_ = kernel.type() == KernelType::squared_exponential && n > 0;
  if (!factorised_) return;
  const int dim = grid.dimension();
  factors_.resize(static_cast<std::size_t>(dim));
  for (int d = 0; d < dim; ++d) {
    const int steps = grid.steps()[static_cast<std::size_t>(d)];
    const double l = kernel.isotropic() ? kernel.length_scales()[0] : kernel.length_scales()[d];
    Eigen::MatrixXd& f = factors_[static_cast<std::size_t>(d)];
    f.resize(n, steps);
    for (int s = 0; s < steps; ++s) {
      // Same value as Grid::unit_points produces.
      const double value = static_cast<double>(s) / static_cast<double>(steps - 1);
      const auto t = (value - gp.inputs().col(d).array()) / l;
      f.col(s) = (-0.5 * t.square()).exp().matrix();
    }
  }
  block_.resize(n, std::min<Eigen::Index>(block_points, static_cast<Eigen::Index>(std::min<std::int64_t>(grid.size(), block_points))));
  outer_.resize(n);
}

void GridPosterior::predict(std::int64_t first, Eigen::Index count, Eigen::Ref<Eigen::VectorXd> mean,
                            Eigen::Ref<Eigen::VectorXd> variance) const {
  if (first < 0 || count < 0 || first + count > grid_.size() || mean.size() < count || variance.size() < count)
    throw Error("bo: grid posterior range is outside the grid or the output is too short");
  if (!factorised_) {
    Eigen::MatrixXd points(std::min(count, GaussianProcess::chunk_rows), grid_.dimension());
    for (Eigen::Index done = 0; done < count; done += points.rows()) {
      const Eigen::Index rows = std::min(points.rows(), count - done);
      grid_.unit_points(first + done, rows, points);
      gp_.predict(points.topRows(rows), mean.segment(done, rows), variance.segment(done, rows));
    }
    return;
  }
  for (Eigen::Index done = 0; done < count; done += block_points) {
    const Eigen::Index rows = std::min(block_points, count - done);
    predict_block(first + done, rows, mean.segment(done, rows), variance.segment(done, rows));
  }
}

void GridPosterior::predict_block(std::int64_t first, Eigen::Index count, Eigen::Ref<Eigen::VectorXd> mean,
                                  Eigen::Ref<Eigen::VectorXd> variance) const {
  const auto& steps = grid_.steps();
  const std::size_t dim = steps.size();
  std::vector<int> digit(dim);
  std::int64_t rest = first;
  for (std::size_t i = 0; i < dim; ++i) {
    digit[i] = static_cast<int>(rest % steps[i]);
    rest /= steps[i];
  }
  const double s2 = gp_.kernel().signal_variance();
  auto kstar = block_.leftCols(count);
  bool outer_valid = false;
  for (Eigen::Index c = 0; c < count; ++c) {
    // Dimension 0 varies fastest, so the product over the other axes changes once per row of the grid.
    if (!outer_valid) {
      outer_.setConstant(s2);
      for (std::size_t i = 1; i < dim; ++i) outer_.array() *= factors_[i].col(digit[i]).array();
      outer_valid = true;
    }
    kstar.col(c) = outer_.cwiseProduct(factors_[0].col(digit[0]));
    for (std::size_t i = 0; i < dim; ++i) {
      if (i > 0) outer_valid = false;
      if (++digit[i] < steps[i]) break;
      digit[i] = 0;
    }
  }
  mean.noalias() = kstar.transpose() * gp_.weights();
  mean.array() += gp_.mean();
  gp_.cholesky().matrix().triangularView<Eigen::Lower>().solveInPlace(kstar);
  variance = (gp_.prior_variance() - kstar.colwise().squaredNorm().transpose().array()).max(0.0).matrix();
}

}  // namespace wbtune::bo
