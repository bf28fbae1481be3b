#include "wbtune/control/axis_subset_task.hpp"

#include "wbtune/common/error.hpp"

namespace wbtune::control {

namespace {
constexpr char kAxisLetters[] = "xyz";

// "xz" -> {0, 2}; throws Error naming `label` for an empty string, unknown or repeated letters.
std::vector<int> parse_axes(const std::string& axes, const std::string& label) {
  const std::string choices = std::string("; expected a non-empty subset of \"") + kAxisLetters +
                              "\", each letter at most once (e.g. \"xz\")";
  if (axes.empty()) throw Error(label + ": axes \"\" are empty" + choices);
  std::vector<int> parsed;
  for (const char letter : axes) {
    const int axis = letter == 'x' ? 0 : letter == 'y' ? 1 : letter == 'z' ? 2 : -1;
    if (axis < 0)
      throw Error(label + ": unknown axis '" + std::string(1, letter) + "' in axes \"" + axes + "\"" + choices);
    for (const int seen : parsed)
      if (seen == axis)
        throw Error(label + ": axis '" + std::string(1, letter) + "' repeated in axes \"" + axes + "\"" + choices);
    parsed.push_back(axis);
  }
  return parsed;
}

std::string axes_string(const std::vector<int>& axes) {
  std::string letters;
  for (const int axis : axes) letters += kAxisLetters[axis];
  return letters;
}
}  // namespace

AxisSubsetTask::AxisSubsetTask(std::string name, const std::string& label, const std::string& axes, int nv, double kp,
                               double kd)
    : AxisSubsetTask(std::move(name), label, parse_axes(axes, label), nv, kp, kd) {}

AxisSubsetTask::AxisSubsetTask(std::string name, std::string label, std::vector<int> axes, int nv, double kp, double kd)
    : Task(std::move(name), static_cast<int>(axes.size()), nv, kp, kd), label_(std::move(label)), axes_(std::move(axes)) {}

void AxisSubsetTask::set_axis_weight(int axis, double weight) {
  for (std::size_t row = 0; row < axes_.size(); ++row)
    if (axes_[row] == axis) return set_row_weight(static_cast<int>(row), weight);
  const std::string which = axis >= 0 && axis < 3 ? " (" + std::string(1, kAxisLetters[axis]) + ")" : "";
  throw Error(label_ + ": axis " + std::to_string(axis) + which + " is not one of its axes \"" + axes_string(axes_) +
              "\" (0 = x, 1 = y, 2 = z)");
}

void AxisSubsetTask::throw_non_finite_reference() const { throw Error(label_ + ": reference must be finite"); }

void AxisSubsetTask::apply_law_on_axes(const Eigen::Ref<const Eigen::MatrixXd>& jacobian, const Eigen::Vector3d& error,
                                       const Eigen::Vector3d& error_rate, const Eigen::Vector3d& drift) {
  for (std::size_t row = 0; row < axes_.size(); ++row) {
    const int axis = axes_[row];
    const auto r = static_cast<Eigen::Index>(row);
    A_.row(r) = jacobian.row(axis);
    error_[r] = error[axis];
    error_rate_[r] = error_rate[axis];
    b_[r] = reference_acceleration_[axis] + kp() * error[axis] + kd() * error_rate[axis] - drift[axis];
  }
}

}  // namespace wbtune::control
