#include "wbtune/bo/grid.hpp"

#include "wbtune/common/error.hpp"

#include <cmath>
#include <sstream>

namespace wbtune::bo {

std::vector<double> grid_values(const Eigen::VectorXd& extent, const Eigen::VectorXd& resolution) {
  std::vector<double> out;
  for (Eigen::Index i = 0; i < extent.size() && i < resolution.size(); ++i) {
    const double v = resolution(i) > 0 ? std::round(extent(i) / resolution(i)) + 1.0 : HUGE_VAL;
    out.push_back(std::isfinite(v) ? std::max(2.0, v) : HUGE_VAL);
  }
  return out;
}

std::string grid_budget_problem(const std::vector<double>& values, const std::vector<std::string>& names) {
  double points = 1.0;
  std::ostringstream out;
  out.precision(3);
  for (std::size_t i = 0; i < values.size(); ++i) {
    const std::string name = i < names.size() ? names[i] : "variable " + std::to_string(i);
    if (!(values[i] <= kMaxGridValuesPerAxis)) {
      out << "the grid would have " << values[i] << " values along " << name << " (at most " << kMaxGridValuesPerAxis
          << "; the posterior keeps a table of values x samples per axis): use a coarser grid resolution";
      return out.str();
    }
    points *= values[i];
  }
  if (!(points <= kMaxGridPoints)) {
    out << "the grid would have " << points << " points (";
    for (std::size_t i = 0; i < values.size(); ++i) out << (i ? " x " : "") << values[i];
    out << "; at most " << kMaxGridPoints << ": each BO step evaluates every point, about 1 s per million): use a coarser "
        << "grid resolution or fewer variables";
    return out.str();
  }
  return {};
}

std::string grid_refusal(const Eigen::VectorXd& extent, const Eigen::VectorXd& resolution,
                         const std::vector<std::string>& names, const std::string& preset, const std::string& how_to_ask) {
  const std::string problem = grid_budget_problem(grid_values(extent, resolution), names);
  if (problem.empty()) return {};
  return "optimisation.grid: " + problem + " (preset '" + preset + "' searches a grid; the default preset, " + how_to_ask +
         ", searches continuously)";
}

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
