#pragma once
// GP posterior on the points of a Grid, fast for the squared-exponential kernel:
// k(x, x') = s2 prod_d exp(-(x_d - x'_d)^2 / (2 l_d^2)) factorises per dimension, and a grid
// axis has only `steps` values, so the steps x n factors of every axis are computed once and
// k* of a grid point is a product of table columns (no exp per point and sample). The
// variance then needs L^-1 K* for a block of points: one triangular solve with many
// right-hand sides, which runs at matrix-multiply speed. Other kernels fall back to
// GaussianProcess::predict on the generated points. Results equal the plain path up to rounding.
#include "wbtune/bo/gaussian_process.hpp"
#include "wbtune/bo/grid.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace wbtune::bo {

class GridPosterior {
 public:
  // Points per block: K* is n x block_points doubles, small enough to stay in L2 for the
  // sample counts BO sees (n = 30: 240 kB).
  static constexpr Eigen::Index block_points = 1024;

  // Keeps references to both; throws wbtune::Error if the dimensions differ.
  GridPosterior(const GaussianProcess& gp, const Grid& grid);

  bool factorised() const { return factorised_; }  // true: the per-axis table path is used

  // Posterior mean and latent variance at grid points first .. first + count - 1.
  void predict(std::int64_t first, Eigen::Index count, Eigen::Ref<Eigen::VectorXd> mean,
               Eigen::Ref<Eigen::VectorXd> variance) const;

 private:
  void predict_block(std::int64_t first, Eigen::Index count, Eigen::Ref<Eigen::VectorXd> mean,
                     Eigen::Ref<Eigen::VectorXd> variance) const;

  const GaussianProcess& gp_;
  const Grid& grid_;
  bool factorised_ = false;
  std::vector<Eigen::MatrixXd> factors_;  // per dimension: n x steps, column s = factors of grid value s
  mutable Eigen::MatrixXd block_;         // n x block_points workspace (K*, then L^-1 K*)
  mutable Eigen::VectorXd outer_;         // s2 x product of the factors of dimensions 1..d-1
};

}  // namespace wbtune::bo
