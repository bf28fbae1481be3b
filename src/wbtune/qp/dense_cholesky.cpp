#include "wbtune/qp/dense_cholesky.hpp"

#include <cmath>

namespace wbtune::qp {

bool DenseCholesky::compute(const Eigen::MatrixXd& H) {
  const Eigen::Index n = H.rows();
  L_.resize(n, n);
  for (Eigen::Index j = 0; j < n; ++j) {
    double* column = L_.col(j).data();
    for (Eigen::Index i = 0; i < j; ++i) column[i] = 0.0;
    for (Eigen::Index i = j; i < n; ++i) column[i] = H(i, j);
    // column(j:) -= L(j, k) * L(j:, k) for every earlier column k, four columns per pass so
    // that each entry of the column is loaded and stored once per four products.
    Eigen::Index k = 0;
    for (; k + 4 <= j; k += 4) {
      const double a0 = L_(j, k), a1 = L_(j, k + 1), a2 = L_(j, k + 2), a3 = L_(j, k + 3);
      if (a0 == 0.0 && a1 == 0.0 && a2 == 0.0 && a3 == 0.0) continue;
      const double *p0 = L_.col(k).data(), *p1 = L_.col(k + 1).data(), *p2 = L_.col(k + 2).data(),
                   *p3 = L_.col(k + 3).data();
      for (Eigen::Index i = j; i < n; ++i) column[i] -= a0 * p0[i] + a1 * p1[i] + a2 * p2[i] + a3 * p3[i];
    }
    for (; k < j; ++k) {
      const double a = L_(j, k);
      if (a == 0.0) continue;
      const double* p = L_.col(k).data();
      for (Eigen::Index i = j; i < n; ++i) column[i] -= a * p[i];
    }
    const double pivot = column[j];
    if (!(pivot > 0.0)) return false;  // also catches NaN
    const double diagonal = std::sqrt(pivot);
    column[j] = diagonal;
    const double inverse = 1.0 / diagonal;
    for (Eigen::Index i = j + 1; i < n; ++i) column[i] *= inverse;
  }
  return true;
}

// Both solves work in blocks of four unknowns: the small triangle of the block first, then
// the rest of the vector updated (or read) once per block instead of once per unknown.
constexpr Eigen::Index kBlock = 4;

void DenseCholesky::solve_lower_in_place(Eigen::Ref<Eigen::VectorXd> b) const {
  const Eigen::Index n = L_.rows();
  double* x = b.data();
  Eigen::Index j = 0;
  for (; j + kBlock <= n; j += kBlock) {
    for (Eigen::Index t = j; t < j + kBlock; ++t) {
      x[t] /= L_(t, t);
      for (Eigen::Index u = t + 1; u < j + kBlock; ++u) x[u] -= x[t] * L_(u, t);
    }
    const double x0 = x[j], x1 = x[j + 1], x2 = x[j + 2], x3 = x[j + 3];
    const double *p0 = L_.col(j).data(), *p1 = L_.col(j + 1).data(), *p2 = L_.col(j + 2).data(),
                 *p3 = L_.col(j + 3).data();
    for (Eigen::Index i = j + kBlock; i < n; ++i) x[i] -= x0 * p0[i] + x1 * p1[i] + x2 * p2[i] + x3 * p3[i];
  }
  for (; j < n; ++j) {
    x[j] /= L_(j, j);
    for (Eigen::Index i = j + 1; i < n; ++i) x[i] -= x[j] * L_(i, j);
  }
}

void DenseCholesky::solve_lower_transposed_in_place(Eigen::Ref<Eigen::VectorXd> b) const {
  const Eigen::Index n = L_.rows();
  // The last n % 4 unknowns one by one, then blocks of four towards the top.
  Eigen::Index j = n - 1;
  for (; j >= n - n % kBlock; --j) b[j] = (b[j] - L_.col(j).tail(n - 1 - j).dot(b.tail(n - 1 - j))) / L_(j, j);
  Eigen::Vector4d known;  // the block's products with the unknowns already solved below it
  for (Eigen::Index first = n - n % kBlock - kBlock; first >= 0; first -= kBlock) {
    const Eigen::Index below = n - first - kBlock;
    if (below > 0) known.noalias() = L_.block(first + kBlock, first, below, kBlock).transpose() * b.tail(below);
    else known.setZero();
    for (Eigen::Index t = first + kBlock - 1; t >= first; --t) {
      double sum = known[t - first];
      for (Eigen::Index i = t + 1; i < first + kBlock; ++i) sum += L_(i, t) * b[i];
      b[t] = (b[t] - sum) / L_(t, t);
    }
  }
}

void DenseCholesky::solve_in_place(Eigen::Ref<Eigen::VectorXd> b) const {
  solve_lower_in_place(b);
  solve_lower_transposed_in_place(b);
}

}  // namespace wbtune::qp
