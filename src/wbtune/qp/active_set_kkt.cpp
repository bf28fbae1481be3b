#include "wbtune/qp/active_set_kkt.hpp"

#include <cmath>

namespace wbtune::qp {

bool ActiveSetKkt::solve(const DenseCholesky& cholesky, const Eigen::MatrixXd& H, const Eigen::VectorXd& g,
                         const Eigen::MatrixXd& N, const Eigen::VectorXd& b, double dependence_tolerance) {
  const Eigen::Index n = H.rows(), q = N.cols();
  if (q > n) return false;
  V_ = N;
  if (q > 0) {
    for (Eigen::Index k = 0; k < q; ++k) cholesky.solve_lower_in_place(V_.col(k));
    qr_.compute(V_);
    // Without pivoting, |R_kk| is the size of column k's part outside the span of columns < k.
    for (Eigen::Index k = 0; k < q; ++k)
      if (!(std::abs(qr_.matrixQR()(k, k)) > dependence_tolerance * V_.col(k).norm())) return false;
  }
  solve_factored(cholesky, g, b, x_, u_);
  // Refinement: the correction solves the same system for the residuals of  H x + g = N u
  // and  N' x = b.
  r_dual_.noalias() = H * x_;
  r_dual_ += g;
  r_primal_ = b;
  if (q > 0) {
    r_dual_.noalias() -= N * u_;
    r_primal_.noalias() -= N.transpose() * x_;
  }
  solve_factored(cholesky, r_dual_, r_primal_, dx_, du_);
  x_ += dx_;
  u_ += du_;
  return x_.allFinite() && u_.allFinite();
}

void ActiveSetKkt::solve_factored(const DenseCholesky& cholesky, const Eigen::VectorXd& gradient,
                                  const Eigen::VectorXd& rhs, Eigen::VectorXd& x, Eigen::VectorXd& u) {
  const Eigen::Index n = gradient.size(), q = rhs.size();
  // t = Q' L^-1 gradient, applying the reflectors H_0 .. H_{q-1} of Q = H_0 ... H_{q-1}.
  t_ = gradient;
  cholesky.solve_lower_in_place(t_);
  const Eigen::MatrixXd& qr = qr_.matrixQR();
  for (Eigen::Index k = 0; k < q; ++k)
    t_.tail(n - k).applyHouseholderOnTheLeft(qr.col(k).tail(n - k - 1), qr_.hCoeffs()[k], reflector_workspace_);
  // u = R^-1 (t_1 + R^-T b); y = Q [R^-T b; -t_2] overwrites t.
  const auto R = qr.topLeftCorner(q, q).triangularView<Eigen::Upper>();
  s_ = rhs;
  R.transpose().solveInPlace(s_);  // R^-T b
  u = s_ + t_.head(q);
  R.solveInPlace(u);
  t_.head(q) = s_;
  t_.tail(n - q) *= -1.0;
  for (Eigen::Index k = q - 1; k >= 0; --k)
    t_.tail(n - k).applyHouseholderOnTheLeft(qr.col(k).tail(n - k - 1), qr_.hCoeffs()[k], reflector_workspace_);
  cholesky.solve_lower_transposed_in_place(t_);
  x = t_;
}

}  // namespace wbtune::qp
