#pragma once
// Dense products for the QP assembly that skip exact zeros. The operands are small (tens of
// rows) and many of their entries are exactly zero: Jacobian columns of dofs outside a chain,
// mass-matrix entries between branches of the kinematic tree, and the leg elimination, whose
// matrix G only has the floating-base columns. At these sizes Eigen's blocked products spend
// more on packing than on arithmetic and cannot skip zeros. The results are the same sums, in
// another order.
#include <Eigen/Core>

#include <vector>

namespace wbtune::control {

// out += a * b (a: r x k, b: k x c, out: r x c), one column of `a` per nonzero entry of `b`.
void add_product_skipping_zeros(Eigen::Ref<Eigen::MatrixXd> out, const Eigen::Ref<const Eigen::MatrixXd>& a,
                                const Eigen::Ref<const Eigen::MatrixXd>& b);

// The lower triangle (diagonal included) of  out += weight * v v', over the nonzero entries
// of v only (k nonzeros cost k (k + 1) / 2 products, in contiguous runs); the strictly upper
// part of `out` is not touched. `runs` is scratch, kept by the caller so that repeated calls
// do not allocate.
void add_weighted_outer_product_lower(Eigen::Ref<Eigen::MatrixXd> out, const Eigen::Ref<const Eigen::VectorXd>& v,
                                      double weight, std::vector<Eigen::Index>& runs);

// Copies the lower triangle of a square matrix onto its upper one.
void mirror_lower_triangle(Eigen::Ref<Eigen::MatrixXd> m);

}  // namespace wbtune::control
