#pragma once
// One entry of the optimisation vector omega (paper eqs. 15-16): a coordinate or the time of
// one waypoint, with a name and kind for logs, plots and grid resolutions.
#include <string>

namespace wbtune::trajectory {

// What a trajectory's coordinates are; decides the kind of its coordinate variables.
enum class CoordinateKind { CartesianPosition, Joint };

enum class VariableKind { Position, Joint, Time };

// "position", "joint", "time".
std::string to_string(VariableKind kind);

struct OptimizationVariable {
  std::string name;  // e.g. "z'" and "t'" for the inserted waypoint, "x_1", "t_1" for waypoint 1
  VariableKind kind = VariableKind::Position;
  int waypoint = 0;     // 0-based index into the trajectory's current waypoints
  int coordinate = -1;  // column of the coordinate; -1 for the waypoint's time
};

}  // namespace wbtune::trajectory
