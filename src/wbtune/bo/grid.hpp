#pragma once
// The paper's discretised search space: per dimension `steps` equally spaced values that
// include both bounds (the authors used 20). Points are produced from their index, so even a
// grid of millions of points is never stored; the acquisition search walks it in chunks.
#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

namespace wbtune::bo {

// The grid's budget, checked before anything is allocated: every BO step evaluates the
// acquisition on every point (about 1 s per million points and 30 samples), and the posterior
// keeps a table of (values per axis) x (samples) doubles per axis.
inline constexpr double kMaxGridPoints = 1e6;
inline constexpr double kMaxGridValuesPerAxis = 1e4;

// Values per axis of a grid of `extent` (upper - lower) at `resolution`, both bounds
// included, as doubles so that no count overflows; what the optimiser will use.
std::vector<double> grid_values(const Eigen::VectorXd& extent, const Eigen::VectorXd& resolution);
// Empty when such a grid fits the budget; else why not, naming the axis (`names`), the counts,
// the memory and the limits.
std::string grid_budget_problem(const std::vector<double>& values, const std::vector<std::string>& names);
// The same for the grid of `extent` at `resolution` that `preset` would search, worded as a
// refusal that names the way out: the default preset searches continuously (`how_to_ask`:
// how the caller asks for it, e.g. "--preset default").
std::string grid_refusal(const Eigen::VectorXd& extent, const Eigen::VectorXd& resolution,
                         const std::vector<std::string>& names, const std::string& preset, const std::string& how_to_ask);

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
