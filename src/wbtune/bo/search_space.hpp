#pragma once
// A box in the user's real units. The GP works in the unit cube, because one length-scale
// prior then fits every dimension whatever its units (the paper's "feature scaling").
#include <Eigen/Core>

#include <string>

namespace wbtune::bo {

class SearchSpace {
 public:
  // Throws wbtune::Error unless both vectors have the same non-zero size, are finite and
  // lower[i] < upper[i] for every i.
  SearchSpace(Eigen::VectorXd lower, Eigen::VectorXd upper);

  int dimension() const { return static_cast<int>(lower_.size()); }
  const Eigen::VectorXd& lower() const { return lower_; }
  const Eigen::VectorXd& upper() const { return upper_; }

  // Throws unless x has the right size, is finite and lies inside the box (up to a relative
  // tolerance of 1e-9 of each range, so values printed and parsed back still pass).
  void check_point(const Eigen::VectorXd& x, const std::string& what) const;

  Eigen::VectorXd to_unit(const Eigen::VectorXd& x) const;
  Eigen::VectorXd from_unit(const Eigen::VectorXd& unit) const;

 private:
  Eigen::VectorXd lower_;
  Eigen::VectorXd upper_;
};

}  // namespace wbtune::bo
