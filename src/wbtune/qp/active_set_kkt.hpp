#pragma once
// Optimum of a strictly convex QP restricted to a known active set, taken as equalities:
//
//   minimise  1/2 x' H x + g' x   subject to  N' x = b      (N: n x q, one column per constraint)
//
// with the multipliers u of  H x + g = N u. The active-set solver's warm start uses it to test
// the previous solve's active set with one factorisation of the q normals, instead of adding
// them to the dual method's factorisation one at a time (O(n^2) each, after an O(n^3) inverse
// of the Cholesky factor): for the controller's QPs that set-up was most of the solve.
//
// Method: null-space form in the metric of H. With H = L L' and y = L' x the problem is
// min 1/2 |y|^2 + c'y subject to V'y = b, where c = L^-1 g and V = L^-1 N. A Householder QR
// V = Q [R; 0] splits y into the part fixed by the constraints and the free rest:
//   y = Q [R^-T b; -(Q'c)_2],   u = R^-1 ((Q'c)_1 + R^-T b),   x = L^-T y.
// One step of iterative refinement with the same factors follows: the controller's H spans
// about ten decades (regularisation weights 1e-7..1e-9), which costs digits in x otherwise.
#include "wbtune/qp/dense_cholesky.hpp"

#include <Eigen/QR>

namespace wbtune::qp {

class ActiveSetKkt {
 public:
  // `cholesky` holds the factorisation of H. Returns false, leaving x and u unspecified,
  // when the columns of N are numerically dependent: some column's part outside the span of
  // the previous ones (in the metric of H^-1) is at most `dependence_tolerance` times its size.
  bool solve(const DenseCholesky& cholesky, const Eigen::MatrixXd& H, const Eigen::VectorXd& g,
             const Eigen::MatrixXd& N, const Eigen::VectorXd& b, double dependence_tolerance);

  const Eigen::VectorXd& x() const { return x_; }
  const Eigen::VectorXd& u() const { return u_; }

 private:
  // x and u for gradient `gradient` and right-hand side `rhs` with the current factors.
  void solve_factored(const DenseCholesky& cholesky, const Eigen::VectorXd& gradient,
                      const Eigen::VectorXd& rhs, Eigen::VectorXd& x, Eigen::VectorXd& u);

  // Workspace, kept between calls so that a solve of the same size allocates nothing.
  Eigen::MatrixXd V_;
  Eigen::HouseholderQR<Eigen::MatrixXd> qr_;
  Eigen::VectorXd x_, u_, dx_, du_, t_, s_, r_dual_, r_primal_;
  double reflector_workspace_[1] = {0.0};
};

}  // namespace wbtune::qp
