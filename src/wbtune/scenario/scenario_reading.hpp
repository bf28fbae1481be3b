#pragma once
// Readers shared by the scenario loader, the task types (tasks/) and the disturbance types
// (disturbances/), so that the same kind of value is checked and reported the same way
// everywhere: lengths within the scenario limits, waypoint trajectories, axis letters, and a
// reference to a task that follows waypoints.
#include "wbtune/scenario/scenario.hpp"
#include "wbtune/io/yaml_map.hpp"

#include <Eigen/Core>

#include <string>

namespace wbtune::scenario {

// Every entry of `v` within +-limits::kMaxLength metres, else map.fail(key, ...).
void check_lengths(const io::YamlMap& map, const std::string& key, const Eigen::MatrixXd& v);
// A 3-vector of lengths (m), checked as above.
Eigen::Vector3d read_position(const io::YamlMap& map, const std::string& key);
// A 3-vector of finite numbers whose norm is at most `most` (`unit` and `why` for the message).
Eigen::Vector3d read_bounded_vector3(const io::YamlMap& map, const std::string& key, double most, const std::string& unit,
                                     const std::string& why);
// The `trajectory` block of a task: waypoints, times or max_velocity, frame.
TrajectorySpec read_trajectory(const io::YamlMap& map);
// "x", "y" or "z" as 0, 1, 2.
int axis_index(const io::YamlMap& map, const std::string& key);
// Fails at `key` unless the scenario's tasks (read before) have one named `name` that follows
// a waypoint trajectory.
void require_trajectory_task(const io::YamlMap& map, const std::string& key, const std::string& name, const Scenario& s);

}  // namespace wbtune::scenario
