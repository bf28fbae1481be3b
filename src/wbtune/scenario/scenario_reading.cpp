#include "wbtune/scenario/scenario_reading.hpp"

#include "wbtune/common/text.hpp"
#include "wbtune/scenario/scenario_limits.hpp"
#include "wbtune/trajectory/waypoint_timing.hpp"

#include <cmath>

namespace wbtune::scenario {

void check_lengths(const io::YamlMap& map, const std::string& key, const Eigen::MatrixXd& v) {
  for (Eigen::Index i = 0; i < v.size(); ++i)
    if (!(std::abs(v.data()[i]) <= limits::kMaxLength))
      map.fail(key, "value " + number_text(v.data()[i]) + " is beyond the limit of +-" + number_text(limits::kMaxLength) +
                        " m (far beyond any robot's reach)");
}

Eigen::Vector3d read_position(const io::YamlMap& map, const std::string& key) {
  const Eigen::Vector3d v = map.vector(key, 3);
  check_lengths(map, key, v);
  return v;
}

Eigen::Vector3d read_bounded_vector3(const io::YamlMap& map, const std::string& key, double most, const std::string& unit,
                                     const std::string& why) {
  const Eigen::Vector3d v = map.vector(key, 3);
  if (!(v.norm() <= most))
    map.fail(key, "has magnitude " + number_text(v.norm()) + " " + unit + ", more than the limit of " + number_text(most) + " " +
                      unit + " (" + why + ")");
  return v;
}

namespace {

void read_waypoint_times(const io::YamlMap& map, TrajectorySpec& spec, const std::string& time_limit_why) {
  if (map.has("max_velocity"))
    map.fail("max_velocity", "contradicts 'times': give the waypoint times or a maximum velocity to derive them from, not both");
  spec.times = map.vector("times", static_cast<int>(spec.points.rows()));
  for (Eigen::Index i = 0; i < spec.times.size(); ++i)
    if (!(spec.times(i) >= 0.0 && spec.times(i) <= limits::kMaxSimulatedSeconds))
      map.fail("times", "time " + std::to_string(i) + " (" + number_text(spec.times(i)) + " s) is outside [0, " +
                            number_text(limits::kMaxSimulatedSeconds) + "] s (" + time_limit_why + ")");
  for (Eigen::Index i = 1; i < spec.times.size(); ++i)
    if (!(spec.times(i) > spec.times(i - 1)))
      map.fail("times", "must increase strictly, but time " + std::to_string(i) + " (" + number_text(spec.times(i)) +
                            ") is not after time " + std::to_string(i - 1) + " (" + number_text(spec.times(i - 1)) + ")");
}

}  // namespace

TrajectorySpec read_trajectory(const io::YamlMap& map) {
  TrajectorySpec spec;
  map.limit_entries("waypoints", limits::kMaxWaypoints, "each waypoint is a segment of the reference");
  spec.points = map.matrix("waypoints", 3);
  if (spec.points.rows() < 2) map.fail("waypoints", "needs at least 2 waypoints");
  check_lengths(map, "waypoints", spec.points);
  const std::string time_limit_why = "a trial simulates at most " + number_text(limits::kMaxSimulatedSeconds) + " s";
  if (map.has("times")) read_waypoint_times(map, spec, time_limit_why);
  spec.max_velocity = map.positive_or("max_velocity", spec.max_velocity);
  if (!map.has("times")) {
    const Eigen::VectorXd times = trajectory::times_from_max_speed(spec.points, spec.max_velocity);
    if (!(times(times.size() - 1) <= limits::kMaxSimulatedSeconds))
      map.fail(map.has("max_velocity") ? "max_velocity" : "waypoints",
               "the waypoints take " + number_text(times(times.size() - 1)) + " s at " + number_text(spec.max_velocity) +
                   " m/s, more than " + number_text(limits::kMaxSimulatedSeconds) + " s (" + time_limit_why + ")");
  }
  spec.absolute = map.choice_or("frame", {"start", "world"}, "start") == "world";
  map.reject_unknown_keys();
  return spec;
}

int axis_index(const io::YamlMap& map, const std::string& key) {
  const std::string axis = map.choice(key, {"x", "y", "z"});
  return axis[0] - 'x';
}

void require_trajectory_task(const io::YamlMap& map, const std::string& key, const std::string& name, const Scenario& s) {
  for (const TaskSpec& t : s.tasks)
    if (t.name == name) {
      if (!t.trajectory) map.fail(key, "task '" + name + "' must be a position task with a trajectory");
      return;
    }
  map.fail(key, "no task named '" + name + "' (tasks: " + joined(s.tasks, [](const TaskSpec& t) { return t.name; }) + ")");
}

}  // namespace wbtune::scenario
