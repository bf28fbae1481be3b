#include "wbtune/bo/incremental_cholesky.hpp"

#include <Eigen/Dense>

#include <cmath>

namespace wbtune::bo {

void IncrementalCholesky::reserve(Eigen::Index size) {
  if (size <= storage_.rows()) return;
  Eigen::Index capacity = 16;
  while (capacity < size) capacity *= 2;
  Eigen::MatrixXd grown = Eigen::MatrixXd::Zero(capacity, capacity);
  grown.topLeftCorner(size_, size_) = storage_.topLeftCorner(size_, size_);
  storage_.swap(grown);
}

bool IncrementalCholesky::append(const Eigen::Ref<const Eigen::VectorXd>& off_diagonal, double diagonal,
                                 double min_pivot_squared) {
  const Eigen::Index n = size_;
  reserve(n + 1);
  // Plain loops with a fixed summation order: the result must not depend on how the
  // compiler or Eigen would vectorise a dot product.
  double pivot_squared = diagonal;
  for (Eigen::Index j = 0; j < n; ++j) {
    double sum = off_diagonal[j];
    for (Eigen::Index m = 0; m < j; ++m) sum -= storage_(j, m) * storage_(n, m);
    const double l = sum / storage_(j, j);
    storage_(n, j) = l;
    pivot_squared -= l * l;
  }
  if (!std::isfinite(pivot_squared) || !(pivot_squared >= min_pivot_squared)) {
    storage_.row(n).head(n).setZero();
    return false;
  }
  storage_(n, n) = std::sqrt(pivot_squared);
  size_ = n + 1;
  return true;
}

void IncrementalCholesky::solve_lower_in_place(Eigen::Ref<Eigen::VectorXd> x) const {
  matrix().triangularView<Eigen::Lower>().solveInPlace(x);
}

void IncrementalCholesky::solve_upper_in_place(Eigen::Ref<Eigen::VectorXd> x) const {
  matrix().transpose().triangularView<Eigen::Upper>().solveInPlace(x);
}

void IncrementalCholesky::solve_rows_in_place(Eigen::Ref<Eigen::MatrixXd> rows) const {
  matrix().transpose().triangularView<Eigen::Upper>().solveInPlace<Eigen::OnTheRight>(rows);
}

double IncrementalCholesky::log_determinant() const {
  double sum = 0.0;
  for (Eigen::Index i = 0; i < size_; ++i) sum += std::log(storage_(i, i));
  return 2.0 * sum;
}

}  // namespace wbtune::bo
