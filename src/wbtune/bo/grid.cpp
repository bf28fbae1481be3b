#include "wbtune/bo/grid.hpp"

#include "wbtune/common/error.hpp"

#include <sstream>

namespace wbtune::bo {

Grid::Grid(std::vector<int> steps) : steps_(std::move(steps)) {
  if (steps_.empty()) throw Error("bo: grid needs a number of steps for at least one dimension");
  size_ = 1;
  for (std::size_t i = 0; i < steps_.size(); ++i) {
    if (steps_[i] < 2) {
      std::ostringstream msg;
      msg << "bo: grid steps for dimension " << i << " is " << steps_[i]
          << "; expected at least 2 (the steps include both bounds)";
      throw Error(msg.str());
    }
    if (size_ > (std::int64_t{1} << 62) / steps_[i]) throw Error("bo: grid has more than 2^62 points");
    size_ *= steps_[i];
  }
}

void Grid::unit_point(std::int64_t index, Eigen::Ref<Eigen::VectorXd> out) const {
  for (std::size_t i = 0; i < steps_.size(); ++i) {
    const std::int64_t k = index % steps_[i];
    index /= steps_[i];
    out[static_cast<Eigen::Index>(i)] = static_cast<double>(k) / static_cast<double>(steps_[i] - 1);
  }
}

Eigen::VectorXd Grid::unit_point(std::int64_t index) const {
  Eigen::VectorXd out(dimension());
  unit_point(index, out);
  return out;
}

void Grid::unit_points(std::int64_t first, Eigen::Index count, Eigen::Ref<Eigen::MatrixXd> out) const {
  // Odometer walk: cheaper than dividing every index, and exact (values are k / (steps - 1)).
  std::vector<int> digit(steps_.size());
  std::int64_t rest = first;
  for (std::size_t i = 0; i < steps_.size(); ++i) {
    digit[i] = static_cast<int>(rest % steps_[i]);
    rest /= steps_[i];
  }
  for (Eigen::Index row = 0; row < count; ++row) {
    for (std::size_t i = 0; i < steps_.size(); ++i)
      out(row, static_cast<Eigen::Index>(i)) = static_cast<double>(digit[i]) / static_cast<double>(steps_[i] - 1);
    for (std::size_t i = 0; i < steps_.size(); ++i) {
      if (++digit[i] < steps_[i]) break;
      digit[i] = 0;
    }
  }
}

}  // namespace wbtune::bo
