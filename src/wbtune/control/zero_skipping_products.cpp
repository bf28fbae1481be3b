#include "wbtune/control/zero_skipping_products.hpp"

namespace wbtune::control {

void add_product_skipping_zeros(Eigen::Ref<Eigen::MatrixXd> out, const Eigen::Ref<const Eigen::MatrixXd>& a,
                                const Eigen::Ref<const Eigen::MatrixXd>& b) {
  const Eigen::Index rows = a.rows();
  for (Eigen::Index col = 0; col < b.cols(); ++col) {
    double* target = out.col(col).data();
    for (Eigen::Index k = 0; k < b.rows(); ++k) {
      const double scale = b(k, col);
      if (scale == 0.0) continue;
      const double* source = a.col(k).data();
      for (Eigen::Index r = 0; r < rows; ++r) target[r] += scale * source[r];
    }
  }
}

void add_weighted_outer_product_lower(Eigen::Ref<Eigen::MatrixXd> out, const Eigen::Ref<const Eigen::VectorXd>& v,
                                      double weight, std::vector<Eigen::Index>& nonzeros) {
  nonzeros.clear();
  for (Eigen::Index i = 0; i < v.size(); ++i)
    if (v[i] != 0.0) nonzeros.push_back(i);
  const std::size_t count = nonzeros.size();
  for (std::size_t b = 0; b < count; ++b) {
    const Eigen::Index col = nonzeros[b];
    const double scale = weight * v[col];
    double* target = out.col(col).data();
    for (std::size_t a = b; a < count; ++a) target[nonzeros[a]] += scale * v[nonzeros[a]];
  }
}

void mirror_lower_triangle(Eigen::Ref<Eigen::MatrixXd> m) {
  for (Eigen::Index col = 1; col < m.cols(); ++col)
    for (Eigen::Index row = 0; row < col; ++row) m(row, col) = m(col, row);
}

}  // namespace wbtune::control
