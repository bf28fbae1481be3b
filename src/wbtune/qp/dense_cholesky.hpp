#pragma once
// Cholesky factorisation H = L L' of a small dense symmetric positive definite matrix, and
// the triangular solves the QP solver needs. Left-looking (each column of L is the column of
// H minus multiples of the previous columns, four at a time, on contiguous vectorised loops):
// at the controller's sizes (23-65 variables, controller_qp_shapes() in random_qp.hpp) Eigen's
// LLT works in 8-column blocks whose packing and dispatch cost more than the arithmetic.
// Measured with callgrind on the n = 50 floating-base controller QP: 110k instructions per
// factorisation with Eigen's LLT, 83k here.
#include <Eigen/Core>

namespace wbtune::qp {

class DenseCholesky {
 public:
  // Factorises H from its lower triangle (the strictly upper part is not read). Returns false
  // when a pivot is not positive, i.e. H is not positive definite; the factor is then unusable.
  bool compute(const Eigen::MatrixXd& H);

  // L in the lower triangle, zeros above it.
  const Eigen::MatrixXd& matrixL() const { return L_; }

  void solve_lower_in_place(Eigen::Ref<Eigen::VectorXd> b) const;             // b <- L^-1 b
  void solve_lower_transposed_in_place(Eigen::Ref<Eigen::VectorXd> b) const;  // b <- L^-T b
  void solve_in_place(Eigen::Ref<Eigen::VectorXd> b) const;                   // b <- H^-1 b

 private:
  Eigen::MatrixXd L_;
};

}  // namespace wbtune::qp
