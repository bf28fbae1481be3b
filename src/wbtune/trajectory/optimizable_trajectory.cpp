#include "wbtune/trajectory/optimizable_trajectory.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/common/text.hpp"
#include "wbtune/trajectory/waypoint_validation.hpp"

#include <algorithm>
#include <cmath>

namespace wbtune::trajectory {

std::string to_string(VariableKind kind) {
  switch (kind) {
    case VariableKind::Position: return "position";
    case VariableKind::Joint: return "joint";
    case VariableKind::Time: return "time";
  }
  return "unknown";
}

namespace {

constexpr double kBoundsTolerance = 1e-9;  // relative to the interval width

std::string unit_of(VariableKind kind) {
  switch (kind) {
    case VariableKind::Position: return " m";
    case VariableKind::Joint: return " rad";
    case VariableKind::Time: return " s";
  }
  return "";
}

}  // namespace

OptimizableTrajectory::OptimizableTrajectory(WaypointTrajectory trajectory, CoordinateKind kind)
    : trajectory_(std::move(trajectory)), kind_(kind) {
  for (int i = 0; i < trajectory_.waypoint_count(); ++i) {
    std::string label = "_";  // appended, not "_" + ..., which trips GCC 12's -Wrestrict false positive
    label += std::to_string(i);
    waypoint_labels_.push_back(std::move(label));
  }
}

int OptimizableTrajectory::insert_waypoint(double time) {
  const Eigen::VectorXd& times = trajectory_.times();
  if (!std::isfinite(time) || !(time > trajectory_.start_time()) || !(time < trajectory_.end_time())) {
    throw Error("optimisation waypoint: time t' = " + number_text(time) +
                " s must lie strictly between the first and last waypoint times (" +
                number_text(trajectory_.start_time()) + " s, " + number_text(trajectory_.end_time()) + " s)");
  }
  const auto* upper = std::upper_bound(times.data(), times.data() + times.size(), time);
  const int index = static_cast<int>(upper - times.data());
  if (times(index - 1) == time) {
    throw Error("optimisation waypoint: time t' = " + number_text(time) + " s equals the time of waypoint " +
                std::to_string(index - 1) + "; waypoint times must be strictly increasing");
  }
  const int n = trajectory_.waypoint_count();
  Eigen::VectorXd new_times(n + 1);
  Eigen::MatrixXd new_points(n + 1, trajectory_.dimension());
  new_times << times.head(index), time, times.tail(n - index);
  new_points << trajectory_.points().topRows(index), trajectory_.position(time).transpose(),
      trajectory_.points().bottomRows(n - index);
  trajectory_ = WaypointTrajectory(new_times, new_points, trajectory_.coordinate_names());

  ++insertions_;
  std::string label = "'";
  if (insertions_ > 1) label += std::to_string(insertions_);
  waypoint_labels_.insert(waypoint_labels_.begin() + index, label);
  for (auto& variable : variables_) {
    if (variable.waypoint >= index) ++variable.waypoint;
  }
  return index;
}

void OptimizableTrajectory::select(int waypoint, const std::vector<std::string>& coordinates, bool include_time) {
  if (bounds_.lower.size() > 0) {
    throw Error("optimisation variables: bounds are already set; select every variable before setting bounds");
  }
  if (waypoint < 0 || waypoint >= trajectory_.waypoint_count()) {
    throw Error("optimisation variables: waypoint " + std::to_string(waypoint) + " does not exist; the trajectory has " +
                std::to_string(trajectory_.waypoint_count()) + " waypoints (0-based indices)");
  }
  if (coordinates.empty() && !include_time) {
    throw Error("optimisation variables: nothing selected for waypoint " + std::to_string(waypoint) +
                " (no coordinates and no time)");
  }
  const auto& names = trajectory_.coordinate_names();
  std::vector<OptimizationVariable> added;
  for (const std::string& coordinate : coordinates) {
    const auto found = std::find(names.begin(), names.end(), coordinate);
    if (found == names.end()) {
      const std::string available = joined(names);
      throw Error("optimisation variables: waypoint " + std::to_string(waypoint) + " has no coordinate \"" +
                  coordinate + "\"; available: " + available);
    }
    const auto label = waypoint_labels_[static_cast<std::size_t>(waypoint)];
    added.push_back({coordinate + label,
                     kind_ == CoordinateKind::Joint ? VariableKind::Joint : VariableKind::Position, waypoint,
                     static_cast<int>(found - names.begin())});
  }
  if (include_time) {
    added.push_back({"t" + waypoint_labels_[static_cast<std::size_t>(waypoint)], VariableKind::Time, waypoint, -1});
  }
  for (const auto& variable : added) {
    const bool duplicate = std::any_of(variables_.begin(), variables_.end(), [&](const OptimizationVariable& v) {
      return v.waypoint == variable.waypoint && v.coordinate == variable.coordinate;
    });
    const auto repeats = std::count_if(added.begin(), added.end(), [&](const OptimizationVariable& v) {
      return v.waypoint == variable.waypoint && v.coordinate == variable.coordinate;
    });
    if (duplicate || repeats > 1) {
      throw Error("optimisation variables: " + variable.name + " is selected twice");
    }
  }
  variables_.insert(variables_.end(), added.begin(), added.end());
}

Eigen::VectorXd OptimizableTrajectory::omega() const {
  Eigen::VectorXd omega(size());
  for (int k = 0; k < size(); ++k) {
    const auto& v = variables_[static_cast<std::size_t>(k)];
    omega(k) = v.coordinate < 0 ? trajectory_.times()(v.waypoint) : trajectory_.points()(v.waypoint, v.coordinate);
  }
  return omega;
}

void OptimizableTrajectory::check_omega(const Eigen::VectorXd& omega, const char* what) const {
  if (omega.size() != size()) {
    throw Error(std::string(what) + ": has " + std::to_string(omega.size()) + " values, expected " +
                std::to_string(size()) + " (one per optimisation variable)");
  }
  for (int k = 0; k < size(); ++k) {
    const auto& v = variables_[static_cast<std::size_t>(k)];
    if (!std::isfinite(omega(k))) {
      throw Error(std::string(what) + ": " + v.name + " is " + number_text(omega(k)) + ", expected a finite value");
    }
    if (bounds_.lower.size() == 0) continue;
    const double lower = bounds_.lower(k), upper = bounds_.upper(k);
    const double slack = kBoundsTolerance * (upper - lower);
    if (omega(k) < lower - slack || omega(k) > upper + slack) {
      throw Error(std::string(what) + ": " + v.name + " = " + number_text(omega(k)) + unit_of(v.kind) +
                  " is outside its bounds [" + number_text(lower) + ", " + number_text(upper) + "]");
    }
  }
}

void OptimizableTrajectory::set_omega(const Eigen::VectorXd& omega) {
  check_omega(omega, "omega");
  Eigen::VectorXd times = trajectory_.times();
  Eigen::MatrixXd points = trajectory_.points();
  for (int k = 0; k < size(); ++k) {
    const auto& v = variables_[static_cast<std::size_t>(k)];
    (v.coordinate < 0 ? times(v.waypoint) : points(v.waypoint, v.coordinate)) = omega(k);
  }
  for (Eigen::Index i = 1; i < times.size(); ++i) {
    if (!(times(i) > times(i - 1))) {
      throw Error("omega: waypoint " + std::to_string(i) + " time " + number_text(times(i)) +
                  " s is not after waypoint " + std::to_string(i - 1) + " time " + number_text(times(i - 1)) +
                  " s (" + "t" + waypoint_labels_[static_cast<std::size_t>(i)] + " vs t" +
                  waypoint_labels_[static_cast<std::size_t>(i - 1)] +
                  "); waypoint times must stay strictly increasing");
    }
  }
  trajectory_ = WaypointTrajectory(times, points, trajectory_.coordinate_names());
}

void OptimizableTrajectory::set_omega(const std::vector<double>& omega) {
  set_omega(Eigen::Map<const Eigen::VectorXd>(omega.data(), static_cast<Eigen::Index>(omega.size())));
}

SearchBounds OptimizableTrajectory::min_max_bounds(const MinMaxBoundsOptions& options) const {
  if (!std::isfinite(options.time_margin_start) || !std::isfinite(options.time_margin_end) ||
      options.time_margin_start < 0.0 || options.time_margin_end < 0.0) {
    throw Error("search bounds: time margins (" + number_text(options.time_margin_start) + ", " +
                number_text(options.time_margin_end) + ") s must be finite and >= 0");
  }
  SearchBounds bounds{Eigen::VectorXd(size()), Eigen::VectorXd(size())};
  for (int k = 0; k < size(); ++k) {
    const auto& v = variables_[static_cast<std::size_t>(k)];
    if (v.coordinate < 0) {
      bounds.lower(k) = trajectory_.times().minCoeff() + options.time_margin_start;
      bounds.upper(k) = trajectory_.times().maxCoeff() - options.time_margin_end;
    } else {
      bounds.lower(k) = trajectory_.points().col(v.coordinate).minCoeff();
      bounds.upper(k) = trajectory_.points().col(v.coordinate).maxCoeff();
    }
    if (!(bounds.lower(k) < bounds.upper(k))) {
      throw Error("search bounds (eq. 17): " + v.name + " gets the empty interval [" + number_text(bounds.lower(k)) +
                  ", " + number_text(bounds.upper(k)) + "]" + unit_of(v.kind) +
                  (v.coordinate < 0 ? std::string(" (time margins too large)")
                                    : " (the coordinate has the same value at every waypoint)") +
                  "; use box bounds for it");
    }
  }
  return bounds;
}

SearchBounds OptimizableTrajectory::box_bounds(const Eigen::VectorXd& half_widths) const {
  if (half_widths.size() != size()) {
    throw Error("search bounds: " + std::to_string(half_widths.size()) + " half-widths, expected " +
                std::to_string(size()) + " (one per optimisation variable)");
  }
  for (int k = 0; k < size(); ++k) {
    if (!std::isfinite(half_widths(k)) || !(half_widths(k) > 0.0)) {
      throw Error("search bounds: half-width of " + variables_[static_cast<std::size_t>(k)].name + " is " +
                  number_text(half_widths(k)) + ", expected a finite value > 0");
    }
  }
  const Eigen::VectorXd centre = omega();
  return {centre - half_widths, centre + half_widths};
}

void OptimizableTrajectory::set_bounds(SearchBounds bounds) {
  if (bounds.lower.size() != size() || bounds.upper.size() != size()) {
    throw Error("search bounds: sizes " + std::to_string(bounds.lower.size()) + " and " +
                std::to_string(bounds.upper.size()) + ", expected " + std::to_string(size()) +
                " (one per optimisation variable)");
  }
  for (int k = 0; k < size(); ++k) {
    if (!std::isfinite(bounds.lower(k)) || !std::isfinite(bounds.upper(k)) || !(bounds.lower(k) < bounds.upper(k))) {
      throw Error("search bounds: " + variables_[static_cast<std::size_t>(k)].name + " has bounds [" +
                  number_text(bounds.lower(k)) + ", " + number_text(bounds.upper(k)) +
                  "], expected finite lower < upper");
    }
  }
  SearchBounds previous = std::move(bounds_);
  bounds_ = std::move(bounds);
  try {
    check_omega(omega(), "current omega");
  } catch (const Error&) {
    bounds_ = std::move(previous);
    throw;
  }
}

Eigen::VectorXd OptimizableTrajectory::grid_resolution(const GridResolution& resolution) const {
  if (!std::isfinite(resolution.position) || !(resolution.position > 0.0) || !std::isfinite(resolution.joint) ||
      !(resolution.joint > 0.0) || resolution.time_steps < 1) {
    throw Error("grid resolution: position " + number_text(resolution.position) + " m, joint " +
                number_text(resolution.joint) + " rad, time steps " + std::to_string(resolution.time_steps) +
                "; expected positive steps and at least 1 time step");
  }
  Eigen::VectorXd steps(size());
  for (int k = 0; k < size(); ++k) {
    switch (variables_[static_cast<std::size_t>(k)].kind) {
      case VariableKind::Position: steps(k) = resolution.position; break;
      case VariableKind::Joint: steps(k) = resolution.joint; break;
      case VariableKind::Time: steps(k) = trajectory_.end_time() / resolution.time_steps; break;
    }
  }
  return steps;
}

}  // namespace wbtune::trajectory
