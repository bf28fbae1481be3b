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
                                      double weight, std::vector<Eigen::Index>& runs) {
  // The nonzeros of v as runs [begin, end) of consecutive entries (a Jacobian row is nonzero
  // on whole kinematic chains, which are numbered consecutively), stored flat.
  runs.clear();
  const Eigen::Index n = v.size();
  for (Eigen::Index i = 0; i < n;) {
    if (v[i] == 0.0) {
      ++i;
      continue;
    }
    const Eigen::Index begin = i;
    while (i < n && v[i] != 0.0) ++i;
    runs.push_back(begin);
    runs.push_back(i);
  }
  const double* values = v.data();
  for (std::size_t rb = 0; rb < runs.size(); rb += 2)
    for (Eigen::Index col = runs[rb]; col < runs[rb + 1]; ++col) {
      const double scale = weight * values[col];
      double* target = out.col(col).data();
      // Rows >= col: the rest of this run, then the later runs, each a contiguous loop.
      for (Eigen::Index row = col; row < runs[rb + 1]; ++row) target[row] += scale * values[row];
      for (std::size_t ra = rb + 2; ra < runs.size(); ra += 2)
        for (Eigen::Index row = runs[ra]; row < runs[ra + 1]; ++row) target[row] += scale * values[row];
    }
}

void mirror_lower_triangle(Eigen::Ref<Eigen::MatrixXd> m) {
  for (Eigen::Index col = 1; col < m.cols(); ++col)
    for (Eigen::Index row = 0; row < col; ++row) m(row, col) = m(col, row);
}

}  // namespace wbtune::control
