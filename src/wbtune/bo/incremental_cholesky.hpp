#pragma once
// Lower Cholesky factor L of a symmetric positive definite matrix that grows by one row and
// column at a time: appending costs O(n^2) (one forward substitution), not O(n^3).
// A from-scratch factorisation is the same appends in order, so it gives bit-for-bit the
// factor an incremental history gives; that is what lets a restored optimiser repeat itself.
#include <Eigen/Core>

namespace wbtune::bo {

class IncrementalCholesky {
 public:
  Eigen::Index size() const { return size_; }
  void clear() { size_ = 0; }

  // Extends the factor by the row [off_diagonal^T, diagonal]. Returns false, leaving the
  // factor unchanged, if the new pivot^2 is below min_pivot_squared (numerically not PD).
  bool append(const Eigen::Ref<const Eigen::VectorXd>& off_diagonal, double diagonal, double min_pivot_squared);

  Eigen::Block<const Eigen::MatrixXd> matrix() const { return storage_.topLeftCorner(size_, size_); }

  // x := L^-1 x and x := L^-T x.
  void solve_lower_in_place(Eigen::Ref<Eigen::VectorXd> x) const;
  void solve_upper_in_place(Eigen::Ref<Eigen::VectorXd> x) const;
  // Rows of `rows` (m x n) := rows * L^-T, i.e. each row r becomes (L^-1 r^T)^T.
  void solve_rows_in_place(Eigen::Ref<Eigen::MatrixXd> rows) const;

  double log_determinant() const;  // log det(L L^T)

 private:
  void reserve(Eigen::Index size);

  // Capacity is a function of the size only (powers of two), so the memory layout, and with
  // it Eigen's vectorisation path, is the same however the factor was built.
  Eigen::MatrixXd storage_;
  Eigen::Index size_ = 0;
};

}  // namespace wbtune::bo
