#pragma once
// The paper's discretised search space: per dimension `steps` equally spaced values that
// include both bounds (the authors used 20). Points are produced from their index, so even a
// grid of millions of points is never stored; the acquisition search walks it in chunks.
#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace wbtune::bo {

class Grid {
 public:
  // Throws wbtune::Error when steps is empty, an entry is < 2, or the grid has more than 2^62 points.
  explicit Grid(std::vector<int> steps);

  int dimension() const { return static_cast<int>(steps_.size()); }
  const std::vector<int>& steps() const { return steps_; }
  std::int64_t size() const { return size_; }

  // Unit-cube coordinates of the point with this index; dimension 0 varies fastest.
  void unit_point(std::int64_t index, Eigen::Ref<Eigen::VectorXd> out) const;
  Eigen::VectorXd unit_point(std::int64_t index) const;

  // Rows [0, count) of `out` receive points first .. first+count-1.
  void unit_points(std::int64_t first, Eigen::Index count, Eigen::Ref<Eigen::MatrixXd> out) const;

 private:
  std::vector<int> steps_;
  std::int64_t size_ = 0;
};

}  // namespace wbtune::bo
